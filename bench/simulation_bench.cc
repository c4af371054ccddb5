// Simulation speed, as ratios to hand-written baselines measured in the same run:
//  - the paper's Figure 4 run (two closed ADRC loops, 1e5 rk4 steps, its eleven signals logged
//    every 1 ms), the engine's simulate phase against the same model as one fused loop
//    (fused_figure4.h);
//  - the same run with the adaptive dopri5 at two tolerances, against the rk4 run;
//  - a harmonic oscillator integrated by the engine (two Integrator blocks and a Gain) and by
//    Boost.Odeint on a hand-written right-hand side, with the same rk4 stepper and step count.
// run_benchmarks.sh prints the ratios of medians.

#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <string>
#include <vector>

#include "bench/fused_figure4.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"

namespace {

using namespace blocksim;

constexpr double kStop = 10.0;
constexpr double kStep = 1e-4;

// The simulate phase of the paper's Figure 4 run, its <simulation> settings replaced by
// `overrides`.
void RunPaperFigure4(benchmark::State& state, const SimulationOverrides& overrides) {
  const std::string path =
      std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/paper/fig4_disturbance.xml";
  LoadOptions options;
  options.simulation = overrides;
  for (auto _ : state) {
    state.PauseTiming();
    LoadedFile file = LoadDiagram(path, StandardBlocks(), options);
    CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
    Simulator simulator(model, file.loaded.config, file.loaded.logs);
    state.ResumeTiming();
    benchmark::DoNotOptimize(simulator.Run());
  }
}

void BM_PaperFigure4Run(benchmark::State& state) { RunPaperFigure4(state, {}); }
BENCHMARK(BM_PaperFigure4Run)->Unit(benchmark::kMillisecond);

// The same run with the adaptive dopri5, at the tolerances of tests/paper/adaptive_run_test.cc
// (both ITAEs within 1e-3 of the rk4 run) and at Simulink's default rtol of 1e-3.
void BM_PaperFigure4Dopri5(benchmark::State& state) {
  RunPaperFigure4(state, {.solver = "dopri5", .rtol = 1e-5, .atol = 1e-6});
}
BENCHMARK(BM_PaperFigure4Dopri5)->Unit(benchmark::kMillisecond);

void BM_PaperFigure4Dopri5Loose(benchmark::State& state) {
  RunPaperFigure4(state, {.solver = "dopri5", .rtol = 1e-3, .atol = 1e-6});
}
BENCHMARK(BM_PaperFigure4Dopri5Loose)->Unit(benchmark::kMillisecond);

// The baseline of BM_PaperFigure4Run: the same run as one hand-written loop.
void BM_PaperFigure4Fused(benchmark::State& state) {
  bench::FusedFigure4 fused;
  for (auto _ : state) benchmark::DoNotOptimize(fused.Run());
}
BENCHMARK(BM_PaperFigure4Fused)->Unit(benchmark::kMillisecond);

void BM_OscillatorEngine(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    Diagram d("oscillator");
    d.Add("v", StandardBlocks().Make("Integrator", {}));
    d.Add("x", StandardBlocks().Make("Integrator", {{"x0", 1.0}}));
    d.Add("minus", StandardBlocks().Make("Gain", {{"k", -1.0}}));
    d.Connect("v.y", "x.u");
    d.Connect("x.y", "minus.u");
    d.Connect("minus.y", "v.u");
    CompiledModel model = CompiledModel::Compile(std::move(d));
    Simulator simulator(
        model, SimulatorConfig{.solver = "rk4", .stop = kStop, .step = kStep, .output_step = 1e-3},
        {{"x.y", -1, "x"}});
    state.ResumeTiming();
    benchmark::DoNotOptimize(simulator.Run());
  }
}
BENCHMARK(BM_OscillatorEngine)->Unit(benchmark::kMillisecond);

// The baseline: x'' = -x written straight into Odeint, nothing logged.
void BM_OscillatorHandWritten(benchmark::State& state) {
  namespace odeint = boost::numeric::odeint;
  for (auto _ : state) {
    std::vector<double> x = {1.0, 0.0};
    odeint::runge_kutta4<std::vector<double>> stepper;
    auto rhs = [](const std::vector<double>& s, std::vector<double>& ds, double) {
      ds[0] = s[1];
      ds[1] = -s[0];
    };
    odeint::integrate_n_steps(stepper, rhs, x, 0.0, kStep, static_cast<size_t>(kStop / kStep));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_OscillatorHandWritten)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
