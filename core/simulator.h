#pragma once
// Integrates a compiled model with a Boost.Odeint stepper chosen by name, landing major steps on
// sample hits, block time events and located zero crossings, and records the requested signals.
// docs/engine.md gives the loop as pseudocode; in short, each major step:
//   1. integrate from t towards min(stop, next sample hit, next time event) with modes held;
//   2. if a zero-crossing function changed sign against its mode, locate the crossing to
//      event_tolerance on the step's interpolant and cut the step there;
//   3. log output-grid points inside the step from the interpolant;
//   4. at the new t: outputs, discrete updates of blocks with a hit, new modes, outputs again,
//      check every state and signal is finite, log the major step.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/compiled_model.h"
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

class Simulator {
 public:
  class Stepper;  // the solver behind the name; simulator_stepper.h

  // Sets up the run at config.start: initial outputs, discrete updates and modes, the first log
  // row. Throws Error for an unknown solver or bad settings, CompileError for an unknown log port.
  Simulator(CompiledModel& model, SimulatorConfig config, std::vector<LogRequest> logs);
  ~Simulator();

  // Called with the simulated time about every 1 % of the run, for progress displays.
  void SetProgressCallback(std::function<void(double time)> callback);

  // Runs to config.stop exactly; call once. Throws SimulationError (naming the block, the state
  // or port, and the time) on a non-finite value or a step-size underflow; the log keeps what
  // was recorded up to then.
  RunStats Run();

  const SignalLog& log() const { return log_; }
  const SimulatorConfig& config() const { return config_; }
  double time() const { return time_; }
  const RunStats& stats() const { return stats_; }
  // The current value of a signal element, e.g. a performance index's final value after Run().
  double SignalValue(const SignalSlot& slot, int element = 0) const;

 private:
  void Evaluate(double time, const std::vector<double>& state);
  bool SettleAt(double time);
  bool AnyCrossed() const;
  double LocateCrossing(double from, double to);
  void RecordGridPointsBefore(double time);
  void Record(double time);
  void CheckFinite() const;
  [[noreturn]] void ReportUnderflow(double time, double step);

  CompiledModel& model_;
  SimulatorConfig config_;
  std::vector<int> log_offsets_;
  std::vector<double> log_row_;
  SignalLog log_;
  std::unique_ptr<Stepper> stepper_;
  std::vector<double> state_;
  std::vector<double> scratch_;
  std::vector<double> crossing_functions_;
  std::vector<char> sliding_;
  double time_ = 0;
  long next_output_ = 0;  // index of the next output-grid point
  std::function<void(double)> progress_;
  RunStats stats_;
  bool ran_ = false;
};

}  // namespace blocksim
