#pragma once
// Integrates a compiled model with a Boost.Odeint stepper chosen by name, landing major steps on
// sample hits, block time events and located zero crossings, and records the requested signals.
// docs/engine.md gives the loop as pseudocode; in short, each major step:
//   1. integrate from t towards min(stop, next sample hit, next time event) with modes held;
//   2. if a zero-crossing function changed sign against its mode, locate the crossing to
//      event_tolerance on the step's interpolant and cut the step there;
//   3. log output-grid points inside the step from the interpolant;
//   4. at the new t: outputs, discrete updates of blocks with a hit, new modes, the blocks'
//      workspaces advanced, outputs again, check every state and signal is finite, log the
//      major step.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/compiled_model.h"
#include "core/run_state.h"
#include "core/signal_log.h"
#include "core/simulator_config.h"

namespace blocksim {

struct RunStats {
  long steps = 0;           // accepted major steps
  long rejected_steps = 0;  // adaptive trial steps the error control refused
  long events = 0;          // located zero crossings
  long derivative_evaluations = 0;
  double wall_seconds = 0;
};

class Stepper;  // the solver behind the name; stepper.h

// A simulator owns one run state of a shared, immutable compiled model: simulators on several
// threads may run one model at once.
class Simulator {
 public:
  // Checks the settings and the logged ports. Throws Error for an unknown solver or bad
  // settings, CompileError for an unknown log port. `model` must outlive the simulator.
  Simulator(const CompiledModel& model, SimulatorConfig config, std::vector<LogRequest> logs);
  ~Simulator();

  // This run's state: tune parameters here (RunState::SetParameter) before Run().
  RunState& state() { return run_; }
  const RunState& state() const { return run_; }

  // Called with the simulated time about every 1 % of the run, for progress displays.
  void SetProgressCallback(std::function<void(double time)> callback);

  // Runs from the initial state at config.start to config.stop exactly: initial outputs,
  // discrete updates and modes, the first log row, then the loop. Each call starts afresh (the
  // log is cleared, tuned parameters stay), so one simulator can run many times. Throws
  // SimulationError (naming the block, the state or port, and the time) on a non-finite value or
  // a step-size underflow; the log keeps what was recorded up to then.
  RunStats Run();

  const SignalLog& log() const { return log_; }
  const SimulatorConfig& config() const { return config_; }
  double time() const { return time_; }
  const RunStats& stats() const { return stats_; }
  // The current value of a signal element, e.g. a performance index's final value after Run().
  double SignalValue(const SignalSlot& slot, int element = 0) const;

 private:
  void Start();
  void Evaluate(double time, const std::vector<double>& state);
  static void EvaluateRightHandSide(void* simulator, const double* x, double* dxdt, double t);
  bool SettleAt(double time);
  bool SettleModes();
  bool AnyCrossed() const;
  double LocateCrossing(double from, double to);
  void RecordGridPointsBefore(double time);
  void Record(double time);
  void CheckFinite() const;
  [[noreturn]] void ReportUnderflow(double time, double step);

  const CompiledModel& model_;
  RunState run_;
  SimulatorConfig config_;
  std::vector<int> log_offsets_;
  std::vector<double> log_row_;
  SignalLog log_;
  std::unique_ptr<Stepper> stepper_;
  std::vector<double> x_;  // the continuous state at time_
  std::vector<double> scratch_;
  std::vector<double> crossing_functions_;
  std::vector<char> sliding_;
  double time_ = 0;
  long next_output_ = 0;  // index of the next output-grid point
  std::function<void(double)> progress_;
  RunStats stats_;
  long rejected_before_ = 0;  // the stepper's count when this run started
};

}  // namespace blocksim
