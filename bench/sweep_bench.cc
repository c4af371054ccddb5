// Sweep speed on the paper's Figure 4: 8 runs with omega0 from 20 to 55 rad/s through one
// StudyRunner (one compiled model) on 1 and on 2 threads (wall time); and the cost of one
// sweep run (an instance loaded from the parsed files, tuned into the shared model, run) beside
// a lone run of the same values as `blocksim run` makes it (files read, loaded, compiled, run),
// whole and cut to one step: the simulation is the same in both, so what differs is the setup.
// run_benchmarks.sh prints the ratios of the medians.

#include <benchmark/benchmark.h>

#include <string>

#include "apps/study_run_overrides.h"
#include "apps/study_runner.h"
#include "apps/sweep_runs.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"
#include "core/study/study_runs.h"

namespace {

using namespace blocksim;

std::string Figure4() {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/paper/fig4_disturbance.xml";
}

StudyDefinition Study() {
  StudyDefinition study;
  study.name = "fig4_omega0";
  study.diagram = Figure4();
  study.grids = {{GridCombine::kCross, {{"omega0", {20, 25, 30, 35, 40, 45, 50, 55}}}}};
  return study;
}

void BM_SweepFigure4(benchmark::State& state) {
  const StudyDefinition study = Study();
  const DiagramSource source = DiagramSource::Read(study.diagram);
  const StudyRunner runner(source, StandardBlocks(), {});
  const SweepControl control{.threads = static_cast<int>(state.range(0))};
  for (auto _ : state) {
    benchmark::DoNotOptimize(RunSweep(runner, study, {0, RunCount(study)}, control));
  }
}
BENCHMARK(BM_SweepFigure4)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Run 3 of the study (omega0 = 35), both ways: whole (the diagram's 10 s, 1e5 steps), and cut
// to its first step (argument 1), which leaves the cost of setting the run up.
constexpr int kRun = 3;

LoadOptions Base(const benchmark::State& state) {
  LoadOptions options;
  if (state.range(0) == 1) options.simulation.stop = 1e-4;  // the diagram's step
  return options;
}

void BM_SweepRun(benchmark::State& state) {
  const StudyDefinition study = Study();
  const DiagramSource source = DiagramSource::Read(study.diagram);
  const StudyRunner runner(source, StandardBlocks(), Base(state));
  for (auto _ : state) benchmark::DoNotOptimize(RecordRun(runner, study, kRun));
}
BENCHMARK(BM_SweepRun)->ArgName("one_step")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_LoneRun(benchmark::State& state) {
  const LoadOptions options = StudyRunLoadOptions(StudyRun(Study(), kRun), Base(state));
  for (auto _ : state) {
    LoadedFile file = LoadDiagram(Figure4(), StandardBlocks(), options);
    const CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
    Simulator simulator(model, file.loaded.config, file.loaded.logs);
    benchmark::DoNotOptimize(simulator.Run());
  }
}
BENCHMARK(BM_LoneRun)->ArgName("one_step")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
