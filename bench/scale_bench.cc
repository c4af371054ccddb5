// Cost as models grow, per unit of work, so that flat means linear:
//  - chains of N first-order lags 1/(s + 1) (TransferFunction blocks) driven by a step: time per
//    rk4 step per leaf, N = 10 .. 10,000;
//  - N copies of the paper's NLESO loop (controller and drive, as in
//    diagrams/paper/fig4_disturbance.xml), each with its own observer bandwidth so that their
//    friction and limiter events do not coincide: time per loop for 0.05 s of simulated time.
//  - the same chains as diagram files: load and compile time per leaf (memory_bench.cc measures
//    the memory);
// run_benchmarks.sh prints each per-unit median as a ratio to the smallest model's, from one run.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/chain_file.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"

namespace {

using namespace blocksim;

using bench::kChainStep;
using bench::kChainSteps;

void BM_Chain(benchmark::State& state) {
  const int leaves = static_cast<int>(state.range(0));
  Diagram d("chain");
  d.Add("input", StandardBlocks().Make("Step", {{"time", 0.0}, {"before", 0.0}, {"after", 1.0}}));
  std::string upstream = "input.y";
  for (int k = 0; k < leaves; ++k) {
    const std::string name = "lag" + std::to_string(k);
    d.Add(name,
          StandardBlocks().Make("TransferFunction", {{"numerator", std::vector<double>{1}},
                                                     {"denominator", std::vector<double>{1, 1}}}));
    d.Connect(upstream, name + ".u");
    upstream = name + ".y";
  }
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model,
                      SimulatorConfig{.solver = "rk4",
                                      .stop = kChainSteps * kChainStep,
                                      .step = kChainStep,
                                      .output_step = 10 * kChainStep},
                      {{upstream, -1, "last"}});
  for (auto _ : state) benchmark::DoNotOptimize(simulator.Run());
  state.counters["per_step_per_leaf"] = benchmark::Counter(
      static_cast<double>(kChainSteps) * leaves,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Chain)->Apply(bench::ChainLengths)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadCompileChain(benchmark::State& state) {
  const int leaves = static_cast<int>(state.range(0));
  const std::filesystem::path path = bench::WriteChainFile(leaves);
  for (auto _ : state) {
    LoadedFile file = LoadDiagram(path.string(), StandardBlocks());
    benchmark::DoNotOptimize(CompileLoaded(std::move(file.diagram), file.loaded));
  }
  std::filesystem::remove(path);
  state.counters["per_leaf"] = benchmark::Counter(
      leaves, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LoadCompileChain)
    ->Apply(bench::ChainLengths)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// N NLESO loops, loop k with omega0 = 35 + k / N rad/s.
std::string LoopsDiagram(int loops) {
  const std::string models = std::string(BLOCKSIM_SOURCE_DIR) + "/models/";
  std::string blocks, connections;
  for (int k = 0; k < loops; ++k) {
    const std::string c = "c" + std::to_string(k), p = "p" + std::to_string(k);
    blocks += "<block name=\"" + c + "\" type=\"model\" src=\"" + models +
              "eadrc_nleso.xml\" omega0=\"" + std::to_string(35.0 + double(k) / loops) + "\"/>\n";
    blocks += "<block name=\"" + p + "\" type=\"model\" src=\"" + models + "pmdc_drive.xml\"/>\n";
    connections += "<connect from=\"ref.y\" to=\"" + c + ".r\"/>\n";
    connections += "<connect from=\"" + p + ".y_measured\" to=\"" + c + ".y\"/>\n";
    connections += "<connect from=\"" + p + ".v_applied\" to=\"" + c + ".u_applied\"/>\n";
    connections += "<connect from=\"" + c + ".u\" to=\"" + p + ".v\"/>\n";
    connections += "<connect from=\"zero.y\" to=\"" + p + ".T_ext\"/>\n";
  }
  return "<diagram name=\"loops\">\n<simulation stop=\"0.05\" solver=\"rk4\" step=\"1e-4\" "
         "output-step=\"1e-3\"/>\n<blocks>\n<block name=\"ref\" type=\"Step\" time=\"0\" "
         "before=\"0\" after=\"1\"/>\n<block name=\"zero\" type=\"Constant\" value=\"0\"/>\n" +
         blocks + "</blocks>\n<connections>\n" + connections +
         "</connections>\n<log><signal port=\"p0.y\" as=\"y0\"/></log>\n</diagram>\n";
}

void BM_PaperLoops(benchmark::State& state) {
  const int loops = static_cast<int>(state.range(0));
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("blocksim_scale_loops_" + std::to_string(loops) + ".xml");
  std::ofstream(path) << LoopsDiagram(loops);
  LoadedFile file = LoadDiagram(path.string(), StandardBlocks());
  std::filesystem::remove(path);
  CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  Simulator simulator(model, file.loaded.config, file.loaded.logs);
  long events = 0;
  for (auto _ : state) events = simulator.Run().events;
  state.counters["per_loop"] = benchmark::Counter(
      loops, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["events"] = static_cast<double>(events);
}
BENCHMARK(BM_PaperLoops)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
