// Start-up: the wall time of whole blocksim processes for commands that draw nothing, against
// a process that does nothing (/bin/true) started the same way, a run that draws a figure, and
// the paper's Figure 4 run with its figure.
// run_benchmarks.sh prints each as a ratio to /bin/true and its median minus /bin/true's.
//
// BLOCKSIM_STARTUP_EXE, when set, names the executable to measure instead of this build's (to
// compare two builds on the same loaded machine). BLOCKSIM_STARTUP_BASELINE_EXE, when set, names
// another build whose Figure 4 run is measured beside this build's, interleaved with it in the
// same run (BM_StartRunFigure4Baseline).

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

const std::string kSource = BLOCKSIM_SOURCE_DIR;

std::string Executable() {
  const char* chosen = std::getenv("BLOCKSIM_STARTUP_EXE");
  return chosen != nullptr && *chosen != '\0' ? chosen : BLOCKSIM_EXE;
}

// Runs `argv` in `environment` with stdout and stderr to /dev/null and waits for it; whether it
// exited with 0.
bool RunProcess(const std::vector<std::string>& argv, char* const* environment) {
  std::vector<char*> pointers;
  for (const std::string& arg : argv) pointers.push_back(const_cast<char*>(arg.c_str()));
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  const int failed =
      posix_spawn(&pid, pointers[0], &actions, nullptr, pointers.data(), environment);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) return false;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void Measure(benchmark::State& state, const std::vector<std::string>& argv,
             char* const* environment = environ) {
  for (auto _ : state) {
    if (!RunProcess(argv, environment)) {
      state.SkipWithError(("failed: " + argv[0] + " " + argv[1]).c_str());
      break;
    }
  }
}

const std::string kOutput =
    (std::filesystem::temp_directory_path() / "blocksim_startup_bench").string();

void BM_StartTrue(benchmark::State& state) { Measure(state, {"/bin/true"}); }
void BM_StartVersion(benchmark::State& state) { Measure(state, {Executable(), "--version"}); }
void BM_StartBlocks(benchmark::State& state) { Measure(state, {Executable(), "blocks"}); }
void BM_StartValidate(benchmark::State& state) {
  Measure(state, {Executable(), "validate", kSource + "/diagrams/paper/fig4_disturbance.xml"});
}
// A 0.2 s first-order lag (200 rk4 steps) whose diagram has no figure.
void BM_StartRunWithoutFigures(benchmark::State& state) {
  Measure(state,
          {Executable(), "run", kSource + "/tests/cli/data/first_order.xml", "-q", "-o", kOutput});
}
// The same kind of run with one 320 x 240 figure: what the first figure costs.
const std::vector<std::string> kRunWithAFigure = {
    Executable(), "run", kSource + "/tests/cli/data/ramp_integral.xml", "-q", "-o", kOutput};
void BM_StartRunWithAFigure(benchmark::State& state) { Measure(state, kRunWithAFigure); }
// The same with Mesa's shader cache off, so that the process compiles its shaders itself: what
// the cache, which keeps them between processes, saves a first figure.
void BM_StartRunWithAFigureUncached(benchmark::State& state) {
  std::vector<std::string> variables = {"MESA_SHADER_CACHE_DISABLE=true"};
  for (char** variable = environ; *variable != nullptr; ++variable) {
    variables.push_back(*variable);
  }
  std::vector<char*> environment;
  for (std::string& variable : variables) environment.push_back(variable.data());
  environment.push_back(nullptr);
  Measure(state, kRunWithAFigure, environment.data());
}

// The paper's Figure 4 run as `blocksim run` makes it: load, 1e5 rk4 steps of both loops, the
// log and its 1600 x 1200 two-panel figure. The graphics are made ready beside the simulation.
std::vector<std::string> RunFigure4(const std::string& executable) {
  return {executable, "run", kSource + "/diagrams/paper/fig4_disturbance.xml", "-q", "-o", kOutput};
}
void BM_StartRunFigure4(benchmark::State& state) { Measure(state, RunFigure4(Executable())); }

const bool kBaselineRegistered = [] {
  const char* baseline = std::getenv("BLOCKSIM_STARTUP_BASELINE_EXE");
  if (baseline == nullptr || *baseline == '\0') return false;
  benchmark::RegisterBenchmark(
      "BM_StartRunFigure4Baseline",
      [run = RunFigure4(baseline)](benchmark::State& state) { Measure(state, run); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  return true;
}();

BENCHMARK(BM_StartTrue)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartVersion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartBlocks)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartValidate)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartRunWithoutFigures)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartRunWithAFigure)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartRunWithAFigureUncached)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StartRunFigure4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
