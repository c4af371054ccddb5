// Cost as models grow, per unit of work, so that flat means linear:
//  - chains of N first-order lags 1/(s + 1) (TransferFunction blocks) driven by a step: time per
//    rk4 step per leaf, N = 10 .. 10,000;
//  - the same chains as diagram files: load and compile time per leaf (memory_bench.cc measures
//    the memory);
//  - N copies of the paper's LESO loop, each with its own observer bandwidth so that their
//    friction events do not coincide: time per loop for 2 s of simulated time, as parts of one
//    model and joined into one part.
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

// N LESO loops (controller and drive, as in diagrams/paper/fig4_disturbance.xml), loop k with
// omega0 = 35 + k / N rad/s, for 2 s: each motor sticks and slides near 1.2 s, some 450 located
// events a loop, none at the same time as another loop's. `joined`: one more block, the integral
// of the sum of all speeds, so that a signal joins the loops into one part and every event
// cuts the whole model's step (docs/engine.md, "Events local to their part").
std::string LoopsDiagram(int loops, bool joined) {
  const std::string models = std::string(BLOCKSIM_SOURCE_DIR) + "/models/";
  std::string blocks, connections;
  for (int k = 0; k < loops; ++k) {
    const std::string c = "c" + std::to_string(k), p = "p" + std::to_string(k);
    blocks += "<block name=\"" + c + "\" type=\"model\" src=\"" + models +
              "eadrc_leso.xml\" omega0=\"" + std::to_string(35.0 + double(k) / loops) + "\"/>\n";
    blocks += "<block name=\"" + p + "\" type=\"model\" src=\"" + models + "pmdc_drive.xml\"/>\n";
    connections += "<connect from=\"ref.y\" to=\"" + c + ".r\"/>\n";
    connections += "<connect from=\"" + p + ".y_measured\" to=\"" + c + ".y\"/>\n";
    connections += "<connect from=\"" + p + ".v_applied\" to=\"" + c + ".u_applied\"/>\n";
    connections += "<connect from=\"" + c + ".u\" to=\"" + p + ".v\"/>\n";
    connections += "<connect from=\"zero.y\" to=\"" + p + ".T_ext\"/>\n";
    if (joined) {
      connections +=
          "<connect from=\"" + p + ".y\" to=\"speeds.u" + std::to_string(k + 1) + "\"/>\n";
    }
  }
  if (joined) {
    blocks += "<block name=\"speeds\" type=\"Sum\" signs=\"" + std::string(loops, '+') + "\"/>\n";
    blocks += "<block name=\"total\" type=\"Integrator\"/>\n";
    connections += "<connect from=\"speeds.y\" to=\"total.u\"/>\n";
  }
  return "<diagram name=\"loops\">\n<simulation stop=\"2\" solver=\"rk4\" step=\"1e-4\" "
         "output-step=\"1e-3\"/>\n<blocks>\n<block name=\"ref\" type=\"Step\" time=\"0\" "
         "before=\"0\" after=\"1\"/>\n<block name=\"zero\" type=\"Constant\" value=\"0\"/>\n" +
         blocks + "</blocks>\n<connections>\n" + connections +
         "</connections>\n<log><signal port=\"p0.y\" as=\"y0\"/></log>\n</diagram>\n";
}

void RunLoops(benchmark::State& state, bool joined) {
  const int loops = static_cast<int>(state.range(0));
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("blocksim_scale_loops_" + std::to_string(loops) + ".xml");
  std::ofstream(path) << LoopsDiagram(loops, joined);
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

void BM_PaperLoops(benchmark::State& state) { RunLoops(state, false); }
BENCHMARK(BM_PaperLoops)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same loops joined into one part: the cost of events that cut the whole model.
void BM_PaperLoopsJoined(benchmark::State& state) { RunLoops(state, true); }
BENCHMARK(BM_PaperLoopsJoined)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
