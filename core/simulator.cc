#include "core/simulator.h"

#include <chrono>
#include <cmath>

#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/sgn.h"
#include "core/stepper.h"

namespace blocksim {
namespace {

void CheckConfig(const SimulatorConfig& config) {
  auto fail = [](const std::string& message) { throw Error({}, "simulation: " + message); };
  if (!std::isfinite(config.start) || !std::isfinite(config.stop) || config.stop <= config.start) {
    fail("stop (" + FormatNumber(config.stop) + ") must be finite and after start (" +
         FormatNumber(config.start) + ")");
  }
  if (!(config.step > 0)) fail("step must be positive, got " + FormatNumber(config.step));
  if (!(config.rtol > 0) || !(config.atol > 0)) fail("rtol and atol must be positive");
  if (config.max_step < 0) fail("max-step must not be negative");
  if (config.output_step < 0) fail("output-step must not be negative");
  if (!(config.event_tolerance > 0)) fail("event-tolerance must be positive");
}

}  // namespace

Simulator::Simulator(const CompiledModel& model, SimulatorConfig config,
                     std::vector<LogRequest> logs)
    : model_(model), run_(model), config_(std::move(config)), log_({}) {
  CheckConfig(config_);
  // An adaptive step must not outgrow the run: with modes held, a zero-crossing function whose
  // input is smooth can go out and back within one long step unseen.
  if (config_.max_step == 0) config_.max_step = (config_.stop - config_.start) / 50;
  std::vector<std::string> names;
  for (const LogRequest& request : logs) {
    const SignalSlot slot = model_.FindSignal(request.port, request.element);
    const std::string name = request.name.empty() ? request.port : request.name;
    if (request.element >= 0 || slot.width == 1) {
      log_offsets_.push_back(slot.offset + std::max(request.element, 0));
      names.push_back(name);
    } else {
      for (int k = 0; k < slot.width; ++k) {
        log_offsets_.push_back(slot.offset + k);
        names.push_back(name + "[" + std::to_string(k) + "]");
      }
    }
  }
  log_ = SignalLog(std::move(names));
  log_row_.resize(log_offsets_.size());
  const double span = config_.stop - config_.start;
  const double rows = config_.output_step > 0
                          ? span / config_.output_step
                          : (IsFixedStep(config_.solver) ? span / config_.step : 1024.0);
  log_.Reserve(static_cast<size_t>(std::min(rows, 1e8)) + 16);
  stepper_ = MakeStepper(config_, RightHandSide{this, &Simulator::EvaluateRightHandSide});
  x_ = run_.continuous_initial_state();
  scratch_ = x_;
  crossing_functions_.assign(model_.num_zero_crossings(), 0.0);
  sliding_.assign(model_.num_zero_crossings(), 0);
  // A first reset sizes the stepper's temporaries, so that no run allocates.
  stepper_->Reset(config_.start, x_);
}

Simulator::~Simulator() = default;

void Simulator::EvaluateRightHandSide(void* simulator, const double* x, double* dxdt, double t) {
  Simulator& self = *static_cast<Simulator*>(simulator);
  EvaluationBuffers& buffers = self.run_.buffers();
  buffers.time = t;
  buffers.continuous = x;
  self.model_.EvaluateOutputs(self.run_);
  self.model_.EvaluateDerivatives(self.run_, dxdt);
  ++self.stats_.derivative_evaluations;
}

// The first point of a run: the initial state at config.start, settled, checked and logged.
void Simulator::Start() {
  stats_ = {};
  log_.Clear();
  run_.Reset();
  std::copy(run_.continuous_initial_state().begin(), run_.continuous_initial_state().end(),
            x_.begin());
  std::fill(sliding_.begin(), sliding_.end(), 0);
  time_ = config_.start;
  SettleAt(time_);
  CheckFinite();
  Record(time_);
  next_output_ = 1;
  rejected_before_ = stepper_->rejected_steps();
  stepper_->Reset(time_, x_);
}

void Simulator::SetProgressCallback(std::function<void(double)> callback) {
  progress_ = std::move(callback);
}

void Simulator::Evaluate(double time, const std::vector<double>& state) {
  EvaluationBuffers& buffers = run_.buffers();
  buffers.time = time;
  buffers.continuous = state.data();
  model_.EvaluateOutputs(run_);
}

// Step 4 of the loop: at a major step's time, outputs with the held discrete states and modes,
// then the discrete updates of blocks with a sample hit, then new modes from the zero-crossing
// functions, then the blocks' workspaces advanced, each followed by outputs again if it changed
// anything. Returns whether the right-hand side changed (the stepper must then restart).
bool Simulator::SettleAt(double time) {
  Evaluate(time, x_);
  bool changed = model_.UpdateDiscreteStates(run_);
  if (changed) model_.EvaluateOutputs(run_);
  changed = SettleModes() || changed;
  // The workspaces advance last, with every input settled at this time; what they change can
  // move a crossing function (a relay watches the other threshold), so the modes settle again.
  if (model_.AdvanceWorkspaces(run_)) {
    model_.EvaluateOutputs(run_);
    SettleModes();
    changed = true;
  }
  return changed;
}

// New modes from the zero-crossing functions at the current point, and outputs again if any
// changed; returns whether any did.
bool Simulator::SettleModes() {
  if (model_.num_zero_crossings() == 0) return false;
  model_.EvaluateZeroCrossings(run_, crossing_functions_.data());
  bool modes_changed = false;
  std::vector<double>& modes = run_.modes();
  for (size_t i = 0; i < modes.size(); ++i) {
    // A function that re-crossed at once after its last switch is sliding along its surface:
    // neither side holds, so it takes the middle value (sgn 0) until a step ends uncut.
    const double mode = sliding_[i] ? 0.0 : Sgn(crossing_functions_[i]);
    if (mode != modes[i]) {
      modes[i] = mode;
      modes_changed = true;
    }
  }
  if (modes_changed) model_.EvaluateOutputs(run_);
  return modes_changed;
}

// With the functions evaluated at a point of the current step: has any of them reached the side
// opposite its held mode?
bool Simulator::AnyCrossed() const {
  const std::vector<double>& modes = run_.modes();
  for (size_t i = 0; i < modes.size(); ++i) {
    if (modes[i] != 0 && Sgn(crossing_functions_[i]) == -modes[i]) return true;
  }
  return false;
}

// Bisection on the step's interpolant for the earliest time at which a function has crossed;
// returns the right end of a bracket no wider than event_tolerance.
double Simulator::LocateCrossing(double from, double to) {
  double before = from, after = to;
  while (after - before > config_.event_tolerance) {
    const double middle = 0.5 * (before + after);
    if (middle <= before || middle >= after) break;  // the bracket is down to adjacent doubles
    stepper_->StateAt(middle, scratch_);
    Evaluate(middle, scratch_);
    model_.EvaluateZeroCrossings(run_, crossing_functions_.data());
    (AnyCrossed() ? after : before) = middle;
  }
  stepper_->StateAt(after, x_);
  Evaluate(after, x_);
  model_.EvaluateZeroCrossings(run_, crossing_functions_.data());
  if (after - from <= 2 * config_.event_tolerance) {
    const std::vector<double>& modes = run_.modes();
    for (size_t i = 0; i < modes.size(); ++i) {
      if (modes[i] != 0 && Sgn(crossing_functions_[i]) == -modes[i]) sliding_[i] = 1;
    }
  }
  return after;
}

// Output-grid points strictly inside the step that ends at `time`, from the interpolant.
void Simulator::RecordGridPointsBefore(double time) {
  if (config_.output_step <= 0) return;
  for (;;) {
    const double grid = config_.start + next_output_ * config_.output_step;
    if (grid >= time - config_.event_tolerance) return;
    stepper_->StateAt(grid, scratch_);
    Evaluate(grid, scratch_);
    Record(grid);
    ++next_output_;
  }
}

void Simulator::Record(double time) {
  const std::vector<double>& signals = run_.signals();
  for (size_t k = 0; k < log_offsets_.size(); ++k) log_row_[k] = signals[log_offsets_[k]];
  log_.Append(time, log_row_.data());
}

void Simulator::CheckFinite() const {
  for (size_t i = 0; i < x_.size(); ++i) {
    if (!std::isfinite(x_[i])) {
      throw SimulationError(model_.DescribeContinuousState(static_cast<int>(i)) + " is " +
                                FormatNumber(x_[i]) + " at t = " + FormatNumber(time_),
                            time_);
    }
  }
  const std::vector<double>& signals = run_.signals();
  for (size_t i = 0; i < signals.size(); ++i) {
    if (!std::isfinite(signals[i])) {
      throw SimulationError(model_.DescribeSignal(static_cast<int>(i)) + " is " +
                                FormatNumber(signals[i]) + " at t = " + FormatNumber(time_),
                            time_);
    }
  }
}

void Simulator::ReportUnderflow(double time, double step) {
  // Name the state whose derivative is largest relative to its tolerance: the one the error
  // control cannot follow.
  Evaluate(time, x_);
  scratch_.assign(x_.size(), 0.0);
  model_.EvaluateDerivatives(run_, scratch_.data());
  int fastest = -1;
  double largest = -1;
  for (size_t i = 0; i < x_.size(); ++i) {
    const double scaled = std::abs(scratch_[i]) / (config_.atol + config_.rtol * std::abs(x_[i]));
    if (std::isnan(scaled) || scaled > largest) {
      largest = std::isnan(scaled) ? kNever : scaled;
      fastest = static_cast<int>(i);
    }
  }
  std::string message = "step size underflow (" + FormatNumber(step) +
                        " s) at t = " + FormatNumber(time) + " with solver " + config_.solver;
  if (fastest >= 0) {
    message += "; fastest-changing: " + model_.DescribeContinuousState(fastest);
  }
  throw SimulationError(message, time);
}

RunStats Simulator::Run() {
  const auto wall_start = std::chrono::steady_clock::now();
  Start();
  const double progress_interval = (config_.stop - config_.start) / 100;
  double next_progress = config_.start + progress_interval;
  const double end_tolerance = 1e-12 * std::max(1.0, std::abs(config_.stop));
  while (time_ < config_.stop - end_tolerance) {
    double limit = std::min(config_.stop, model_.NextScheduledTime(run_, time_));
    if (config_.stop - limit <= end_tolerance) limit = config_.stop;
    const double from = time_;
    double to;
    try {
      to = stepper_->Step(limit);
    } catch (const StepSizeUnderflow& underflow) {
      ReportUnderflow(underflow.time, underflow.step);
    }
    bool restart = false;
    if (model_.num_zero_crossings() > 0) {
      Evaluate(to, stepper_->state());
      model_.EvaluateZeroCrossings(run_, crossing_functions_.data());
      if (AnyCrossed()) {
        to = LocateCrossing(from, to);
        ++stats_.events;
        restart = true;
      }
    }
    RecordGridPointsBefore(to);
    if (!restart) {
      x_ = stepper_->state();
      std::fill(sliding_.begin(), sliding_.end(), 0);
    }
    time_ = to;
    restart = SettleAt(time_) || restart;
    CheckFinite();
    if (restart) stepper_->Reset(time_, x_);
    ++stats_.steps;
    const double grid = config_.start + next_output_ * config_.output_step;
    if (config_.output_step <= 0) {
      Record(time_);
    } else if (std::abs(grid - time_) <= config_.event_tolerance) {
      Record(time_);
      ++next_output_;
    }
    if (progress_ && time_ >= next_progress) {
      progress_(time_);
      next_progress = time_ + progress_interval;
    }
  }
  stats_.rejected_steps = stepper_->rejected_steps() - rejected_before_;
  stats_.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats_;
}

double Simulator::SignalValue(const SignalSlot& slot, int element) const {
  return run_.signals().at(slot.offset + element);
}

}  // namespace blocksim
