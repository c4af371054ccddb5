// Memory per leaf: chains of N first-order lags (bench/chain_file.h), N = 10 .. 10,000, loaded
// from their file, compiled and run as `blocksim run` runs them (200 rk4 steps, a 20-row log).
// Two counters per chain, each divided by N:
//  - peak_per_leaf: the most heap in use at once above what was in use before the load, from the
//    load to the end of the run (the parsed XML, the diagram, the compiled model, the run state,
//    the stepper and the log);
//  - held_per_leaf: the heap the compiled model and its simulator hold after the run.
// The heap is counted by this executable's own malloc family, which forwards to glibc's and
// keeps a running total: every allocation counts, through operator new, Eigen, pugixml or libc.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <filesystem>

#include "bench/chain_file.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* pointer);
}

namespace {

std::atomic<long> in_use{0};
std::atomic<long> peak{0};

void* Counted(void* pointer) {
  if (pointer != nullptr) {
    const long now = in_use += static_cast<long>(malloc_usable_size(pointer));
    long seen = peak.load(std::memory_order_relaxed);
    while (now > seen && !peak.compare_exchange_weak(seen, now)) {
    }
  }
  return pointer;
}

void Uncount(void* pointer) {
  if (pointer != nullptr) in_use -= static_cast<long>(malloc_usable_size(pointer));
}

}  // namespace

extern "C" {
void* malloc(size_t size) { return Counted(__libc_malloc(size)); }
void* calloc(size_t count, size_t size) { return Counted(__libc_calloc(count, size)); }
void* realloc(void* pointer, size_t size) {
  Uncount(pointer);
  return Counted(__libc_realloc(pointer, size));
}
void* memalign(size_t alignment, size_t size) { return Counted(__libc_memalign(alignment, size)); }
void* aligned_alloc(size_t alignment, size_t size) { return memalign(alignment, size); }
int posix_memalign(void** pointer, size_t alignment, size_t size) {
  *pointer = memalign(alignment, size);
  return *pointer != nullptr ? 0 : ENOMEM;
}
void free(void* pointer) {
  Uncount(pointer);
  __libc_free(pointer);
}
}

namespace {

using namespace blocksim;

void BM_MemoryChain(benchmark::State& state) {
  const int leaves = static_cast<int>(state.range(0));
  const std::filesystem::path path = bench::WriteChainFile(leaves);
  const BlockRegistry& registry = StandardBlocks();
  long peak_bytes = 0, held_bytes = 0;
  for (auto _ : state) {
    const long before = in_use.load();
    peak = before;
    LoadedFile file = LoadDiagram(path.string(), registry);
    CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
    Simulator simulator(model, file.loaded.config, file.loaded.logs);
    simulator.Run();
    peak_bytes = peak.load() - before;
    held_bytes = in_use.load() - before;
  }
  std::filesystem::remove(path);
  state.counters["peak_per_leaf"] = static_cast<double>(peak_bytes) / leaves;
  state.counters["held_per_leaf"] = static_cast<double>(held_bytes) / leaves;
}
BENCHMARK(BM_MemoryChain)->Apply(bench::ChainLengths)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
