#pragma once
// Integrates a compiled model with a Boost.Odeint stepper chosen by name, landing major steps on
// sample hits, block time events and located zero crossings, and records the requested signals.
// docs/engine.md gives the loop as pseudocode; in short, each major step:
//   1. integrate from t towards min(stop, next sample hit, next time event) with modes held;
//   2. if a zero-crossing function left the side of its mode, locate the crossing to
//      event_tolerance on the step's interpolant and cut the step there (with a fixed step,
//      the step of the function's part alone, which is then stepped on to the step's end);
//   3. log output-grid points inside the step from the interpolant;
//   4. at the new t: outputs, discrete updates of blocks with a hit, new modes (a function at an
//      exact zero takes the side it is heading to), the blocks' reset maps, the blocks'
//      workspaces advanced, outputs again, check every state and signal is finite, log the
//      major step.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/compiled_model.h"
#include "core/run_state.h"
#include "core/signal_log.h"
#include "core/simulator_config.h"
#include "core/step_profile.h"
#include "core/time_grid.h"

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

  // Records where the steps of each run go (step_profile.h). Off by default: the loop then pays
  // one test per step, and no error estimate is taken again.
  void EnableStepProfile(bool on);
  // The last run's profile, or nullptr when profiling is off.
  const StepProfile* step_profile() const { return profile_ ? &*profile_ : nullptr; }

  // Called with the simulated time about every 1 % of the run, for progress displays, and at
  // least every kProgressSteps major steps, so that a caller can stop a run that crawls.
  static constexpr long kProgressSteps = 4096;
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
  void EvaluateRates(double* rates);
  void EvaluateFunctions(double* functions);
  void CopyScopeStates(const std::vector<double>& from, std::vector<double>& to) const;
  void EulerProbeState(double delta);
  void EvaluateOutputsAt(double time, const double* state);
  static void EvaluateRightHandSide(void* simulator, const double* x, double* dxdt, double t);
  bool SettleAt(double time, bool initial);
  bool SettleModes(double time, bool initial);
  void UpdateModes(double time, bool after_reset);
  void EvaluatePartsAgain(double time);
  void MarkEvaluated(double time);
  bool ProbeDirections(double time, double delta, bool every);
  void ProbeScope(double time, double delta, bool every);
  bool ResetStates(double time);
  bool Crossed(int function) const;
  bool AnyCrossed() const;
  bool CrossedAtStepEnd();
  bool CrossedAt(double time, bool interpolated);
  void Bisect(double& before, double& after, bool interpolated);
  double LocateCrossing(double from, double to);
  bool HeadsBack(int function, double time);
  bool CrossedPartsMayStepAlone(double to) const;
  void StepCrossedPartsPast(double from, double to);
  void AdvanceOutputGrid();
  void RecordGridPointsBefore(double time);
  void Record(double time);
  void CheckFinite();
  void CheckFiniteSignals(double time) const;
  [[noreturn]] void ReportUnderflow(double time, double step);
  [[noreturn]] void ReportStalledTime(double time, double limit);
  int LimitingState();
  void CheckSamplePeriods() const;

  const CompiledModel& model_;
  RunState run_;
  SimulatorConfig config_;
  std::vector<int> log_offsets_;
  // The ports no input reads that each log row computes: the logged ones and the performance
  // indices (which a failed run reports as they stood at its last row).
  std::vector<CompiledModel::OutputStep> row_outputs_;
  std::vector<double> log_row_;
  SignalLog log_;
  std::unique_ptr<Stepper> stepper_;
  std::vector<double> x_;  // the continuous state at time_
  // What evaluations cover: the whole model, or one part while it steps past its events alone.
  const CompiledModel::Scope* scope_;
  std::vector<double> scratch_;
  // When scratch_ holds the method's own state inside the last step (CrossedAt), its time.
  double method_state_time_ = 0;
  // The point whose outputs the signal buffer holds, if outputs_valid_.
  bool outputs_valid_ = false;
  double evaluated_time_ = 0;
  std::vector<double> evaluated_state_;
  std::vector<double> crossing_functions_;
  // crossing_functions_ are the whole model's at the point the outputs were last evaluated, with
  // the current modes: the settling after an uncrossed step need not compute them again.
  bool functions_current_ = false;
  // While functions_current_: each function is strictly on its mode's side and none slides, so
  // the settling has no mode to change and no zero to probe (CrossedAtStepEnd).
  bool modes_hold_ = false;
  std::vector<char> sliding_;    // per function: neither side holds; mode 0 until a step ends uncut
  std::vector<char> switched_;   // per function: its mode changed at time_
  std::vector<char> may_slide_;  // per function: not a function of a block with a reset map
  bool reset_ = false;           // a block's state jumped at time_
  // The direction probe at an exact zero (ProbeDirections).
  std::vector<double> probe_state_;
  std::vector<double> probe_rate_;
  std::vector<double> probe_functions_;
  // Per reset leaf: its last reset and how many resets in a row came within kZenoGap of the last.
  std::vector<double> last_reset_;
  std::vector<int> quick_resets_;
  // Events local to their part (StepCrossedPartsPast): per part, whether it may step alone and
  // whether it crossed in this step, has a function at zero to probe, or has new modes; the
  // whole model's state at the step's end.
  std::vector<char> part_may_step_alone_;
  std::vector<char> part_crossed_;
  std::vector<char> part_probed_;
  std::vector<char> part_stale_;
  std::vector<double> step_end_;
  double time_ = 0;
  TimeGrid output_grid_;         // the log's rows when config.output_step > 0
  long next_output_ = 0;         // index of the next output-grid point
  double next_output_time_ = 0;  // its time
  std::function<void(double)> progress_;
  RunStats stats_;
  long rejected_before_ = 0;   // the stepper's count when this run started
  int located_function_ = -1;  // the first function that crossed at the last located event
  std::optional<StepProfile> profile_;
  std::vector<int> function_leaf_;  // per zero-crossing function, its leaf (when profiling)
  std::vector<double> profile_errors_;
  long profiled_rejections_ = 0;  // the stepper's count at the last profiled step
  // The first non-finite output seen in a derivative evaluation since the last major step, and
  // when: a NaN made at a stage inside a step shows at the step's end only in the states it
  // reached, and the error should name the block that made it.
  int non_finite_signal_ = -1;
  double non_finite_time_ = 0;
};

}  // namespace blocksim
