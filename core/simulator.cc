#include "core/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/run_limits.h"
#include "core/sgn.h"
#include "core/stepper.h"
#include "core/time_grid.h"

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
  // Time must be able to advance by each interval at the run's times, or the run would stop at
  // one time and never end.
  const double resolution = TimeResolution(config.start, config.stop);
  auto check_interval = [&](const std::string& what, double interval) {
    if (interval >= resolution) return;
    fail(what + " " + FormatNumber(interval) + " s is below the time resolution at the run's " +
         "times, " + DescribeTimeResolution(config.start, config.stop) +
         ": time could not advance by it");
  };
  check_interval("the span stop - start,", config.stop - config.start);
  check_interval("step", config.step);
  if (config.output_step > 0) check_interval("output-step", config.output_step);
  if (config.max_step > 0) check_interval("max-step", config.max_step);
}

}  // namespace

Simulator::Simulator(const CompiledModel& model, SimulatorConfig config,
                     std::vector<LogRequest> logs)
    : model_(model), run_(model), config_(std::move(config)), log_({}), scope_(&model.whole()) {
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
  for (const CompiledModel::OutputStep& step : model_.unread_outputs()) {
    const bool logged = std::any_of(log_offsets_.begin(), log_offsets_.end(), [&](int offset) {
      return offset >= step.offset && offset < step.offset + step.width;
    });
    const bool index =
        model_.block(step.leaf).output_port(step.port).role == OutputRole::kPerformanceIndex;
    if (logged || index) row_outputs_.push_back(step);
  }
  log_row_.resize(log_offsets_.size());
  // The rows the run will log are reserved up front, so that logging allocates nothing during
  // the run, up to about a million; a longer log grows as it goes, so that a run of 1e7 rows
  // (--max-log-rows allows more) does not claim its memory before its first step.
  constexpr double kReservedRows = 1 << 20;
  const double planned_rows = PlannedRunSize(config_).log_rows;
  const double rows = planned_rows > 0 ? planned_rows : 1024.0;
  log_.Reserve(static_cast<size_t>(std::min(rows, kReservedRows)) + 16);
  CheckSamplePeriods();
  output_grid_ = TimeGrid(config_.start, config_.output_step > 0 ? config_.output_step : 1);
  stepper_ = MakeStepper(config_, RightHandSide{this, &Simulator::EvaluateRightHandSide});
  x_ = run_.continuous_initial_state();
  scratch_ = x_;
  evaluated_state_ = x_;
  crossing_functions_.assign(model_.num_zero_crossings(), 0.0);
  sliding_.assign(model_.num_zero_crossings(), 0);
  switched_.assign(model_.num_zero_crossings(), 0);
  // A block with a reset map jumps at its crossings: a function of it that re-crosses at once
  // is an event after an event (a bounce), not a slide. Its accumulation ends in the Zeno
  // diagnostic instead.
  may_slide_.assign(model_.num_zero_crossings(), 1);
  for (int leaf : model_.reset_leaves()) {
    const int offset = model_.slots(leaf).mode_offset;
    std::fill_n(may_slide_.begin() + offset, model_.block(leaf).num_zero_crossings(), 0);
  }
  probe_state_ = x_;
  probe_rate_ = x_;
  probe_functions_ = crossing_functions_;
  last_reset_.assign(model_.reset_leaves().size(), -kNever);
  quick_resets_.assign(model_.reset_leaves().size(), 0);
  step_end_ = x_;
  part_crossed_.assign(model_.parts().size(), 0);
  part_probed_.assign(model_.parts().size(), 0);
  part_stale_.assign(model_.parts().size(), 0);
  part_may_step_alone_.assign(model_.parts().size(), 1);
  for (size_t part = 0; part < model_.parts().size(); ++part) {
    for (int leaf : model_.parts()[part].leaves) {
      if (std::binary_search(run_.workspace_leaves().begin(), run_.workspace_leaves().end(),
                             leaf)) {
        part_may_step_alone_[part] = 0;
      }
    }
  }
  // A first reset sizes the stepper's temporaries, so that no run allocates.
  stepper_->Reset(config_.start, x_);
}

Simulator::~Simulator() = default;

void Simulator::EvaluateRightHandSide(void* simulator, const double* x, double* dxdt, double t) {
  Simulator& self = *static_cast<Simulator*>(simulator);
  self.EvaluateOutputsAt(t, x);
  self.EvaluateRates(dxdt);
  ++self.stats_.derivative_evaluations;
  // One sum tells whether any derivative is non-finite; only then are the outputs searched.
  double sum = 0;
  for (const StateSpan& span : self.scope_->states) {
    for (int k = span.offset; k < span.offset + span.size; ++k) sum += dxdt[k];
  }
  if (!std::isfinite(sum) && self.non_finite_signal_ < 0) {
    self.non_finite_signal_ = self.model_.FirstNonFiniteOutput(self.run_);
    self.non_finite_time_ = t;
  }
}

// Blocks are pure functions of the point and of the discrete states and modes, which change only
// in SettleAt (and there the outputs are evaluated again at once, or marked stale when new modes
// come at the point last evaluated): the signals of the last point evaluated stay valid until
// another point is. A step's end is asked for up to three times in a
// row (the crossing check, the settling, the next step's first stage); it is computed once.
void Simulator::EvaluateOutputsAt(double time, const double* state) {
  EvaluationBuffers& buffers = run_.buffers();
  buffers.time = time;
  buffers.continuous = state;
  // Bit for bit, so that a skipped evaluation is certain to have given the same signals; the
  // states of the scope only, which are all its outputs read (each change of scope forgets the
  // point).
  const auto same_states = [&] {
    for (const StateSpan& span : scope_->states) {
      if (std::memcmp(state + span.offset, evaluated_state_.data() + span.offset,
                      span.size * sizeof(double)) != 0) {
        return false;
      }
    }
    return true;
  };
  if (outputs_valid_ && std::memcmp(&time, &evaluated_time_, sizeof time) == 0 && same_states()) {
    return;
  }
  model_.EvaluateOutputs(run_, *scope_);
  functions_current_ = false;
  outputs_valid_ = true;
  evaluated_time_ = time;
  for (const StateSpan& span : scope_->states) {
    std::copy_n(state + span.offset, span.size, evaluated_state_.begin() + span.offset);
  }
}

// Sample hits of a period below the time resolution round to the time they follow, and time
// would stop there. Checked again at each run's start, since tuning may change a period.
void Simulator::CheckSamplePeriods() const {
  const double resolution = TimeResolution(config_.start, config_.stop);
  for (int leaf = 0; leaf < model_.num_blocks(); ++leaf) {
    const Block& block = run_.block(leaf);
    if (block.discrete_state_size() == 0 || block.sample_time().period >= resolution) continue;
    throw Error(model_.block_origin(leaf),
                "block '" + model_.block_name(leaf) + "': sample period " +
                    FormatNumber(block.sample_time().period) +
                    " s is below the time resolution at the run's times, " +
                    DescribeTimeResolution(config_.start, config_.stop) +
                    ": its sample hits could not advance time");
  }
}

// The first point of a run: the initial state at config.start, settled, checked and logged.
void Simulator::Start() {
  CheckSamplePeriods();
  stats_ = {};
  log_.Clear();
  run_.Reset();
  outputs_valid_ = false;
  std::copy(run_.continuous_initial_state().begin(), run_.continuous_initial_state().end(),
            x_.begin());
  std::fill(sliding_.begin(), sliding_.end(), 0);
  std::fill(last_reset_.begin(), last_reset_.end(), -kNever);
  std::fill(quick_resets_.begin(), quick_resets_.end(), 0);
  non_finite_signal_ = -1;
  functions_current_ = false;
  time_ = config_.start;
  SettleAt(time_, true);
  CheckFinite();
  Record(time_);
  next_output_ = 1;
  next_output_time_ = output_grid_.At(next_output_);
  rejected_before_ = stepper_->rejected_steps();
  profiled_rejections_ = rejected_before_;
  if (profile_) *profile_ = {};
  stepper_->Reset(time_, x_);
}

void Simulator::EnableStepProfile(bool on) {
  if (!on) {
    profile_.reset();
    return;
  }
  profile_.emplace();
  function_leaf_.assign(model_.num_zero_crossings(), -1);
  for (int leaf = 0; leaf < model_.num_blocks(); ++leaf) {
    std::fill_n(function_leaf_.begin() + model_.slots(leaf).mode_offset,
                model_.block(leaf).num_zero_crossings(), leaf);
  }
}

// The state with the largest scaled error in the last trial step's error estimate, or -1. The
// estimate takes the step again: its evaluations are no part of the run's counts, and the
// outputs of the step's end are evaluated again when next asked for.
int Simulator::LimitingState() {
  const long evaluations = stats_.derivative_evaluations;
  const bool estimated = stepper_->ScaledErrors(profile_errors_);
  stats_.derivative_evaluations = evaluations;
  outputs_valid_ = false;
  if (!estimated || profile_errors_.empty()) return -1;
  return static_cast<int>(std::max_element(profile_errors_.begin(), profile_errors_.end()) -
                          profile_errors_.begin());
}

void Simulator::SetProgressCallback(std::function<void(double)> callback) {
  progress_ = std::move(callback);
}

void Simulator::Evaluate(double time, const std::vector<double>& state) {
  EvaluateOutputsAt(time, state.data());
}

// The derivatives in the current scope. A part's leaves the other elements of `rates` as they
// were: what a step of the part alone makes of the other states is never read, since only the
// part's own states are taken from it (CopyScopeStates), so that no work on the whole state
// vector is done per evaluation of a part.
void Simulator::EvaluateRates(double* rates) { model_.EvaluateDerivatives(run_, *scope_, rates); }

void Simulator::EvaluateFunctions(double* functions) {
  model_.EvaluateZeroCrossings(run_, *scope_, functions);
}

// The states of the current scope, from `from` into their places in `to`.
void Simulator::CopyScopeStates(const std::vector<double>& from, std::vector<double>& to) const {
  for (const StateSpan& span : scope_->states) {
    std::copy_n(from.begin() + span.offset, span.size, to.begin() + span.offset);
  }
}

// probe_state_ = x_ + delta probe_rate_, in the current scope: one Euler step of `delta`.
void Simulator::EulerProbeState(double delta) {
  for (const StateSpan& span : scope_->states) {
    for (int k = span.offset; k < span.offset + span.size; ++k) {
      probe_state_[k] = x_[k] + delta * probe_rate_[k];
    }
  }
}

// Step 4 of the loop: at a major step's time, outputs with the held discrete states and modes,
// then the discrete updates of blocks with a sample hit, then new modes from the zero-crossing
// functions, then the reset maps of blocks whose modes changed, then the blocks' workspaces
// advanced, each followed by outputs again if it changed anything. Returns whether the
// right-hand side or the state changed (the stepper must then restart). At the start of a run
// (`initial`) the first modes are no events: nothing resets and nothing counts as switched.
bool Simulator::SettleAt(double time, bool initial) {
  Evaluate(time, x_);
  bool changed = model_.UpdateDiscreteStates(run_);
  if (changed) {
    model_.EvaluateOutputs(run_, model_.whole());
    functions_current_ = false;
  }
  changed = SettleModes(time, initial) || changed;
  // The workspaces advance last, with every input settled at this time; what they change can
  // move a crossing function (a relay watches the other threshold), so the modes follow.
  if (model_.AdvanceWorkspaces(run_)) {
    model_.EvaluateOutputs(run_, model_.whole());
    functions_current_ = false;
    if (model_.num_zero_crossings() > 0) UpdateModes(time, false);
    changed = true;
  }
  return changed;
}

// New modes at (time, x_), then the reset maps of the blocks whose modes changed. Returns
// whether any mode changed or any state jumped.
bool Simulator::SettleModes(double time, bool initial) {
  reset_ = false;
  if (model_.num_zero_crossings() == 0) return false;
  if (functions_current_ && modes_hold_) {
    // What UpdateModes would find: every mode as it was, so nothing switched and nothing resets.
    functions_current_ = false;
    for (int i : scope_->functions) switched_[i] = 0;
    return false;
  }
  std::vector<double>& modes = run_.modes();
  run_.previous_modes() = modes;
  UpdateModes(time, false);
  if (initial) run_.previous_modes() = modes;
  if (!model_.reset_leaves().empty() && run_.modes() != run_.previous_modes()) {
    reset_ = ResetStates(time);
    // The jump moves the functions that read the state: their modes follow at once.
    if (reset_) UpdateModes(time, true);
  }
  bool modes_changed = false;
  const double* const previous = run_.previous_modes().data();
  char* const switched = switched_.data();
  for (int i : scope_->functions) {
    switched[i] = modes[i] != previous[i];
    modes_changed = modes_changed || switched[i];
  }
  return modes_changed || reset_;
}

// The modes at (time, x_): the side each function is on; at an exact zero, the side it is
// heading to; 0 while it slides. Right after a reset (`after_reset`), every function takes the
// side it is on ten tolerances later: a reset leaves the functions that read the state within a
// located bracket of their surface (a ball an event tolerance below the floor, rising), and a
// function about to cross back must count as across, or its next crossing, out and back within
// one step, would go unseen. Leaves the outputs evaluated there with the new modes.
//
// In a model of parts, the outputs are evaluated again only in the parts whose modes changed or
// that were probed, so that an event or a held limit in one part costs the others nothing.
void Simulator::UpdateModes(double time, bool after_reset) {
  if (!functions_current_) EvaluateFunctions(crossing_functions_.data());
  functions_current_ = false;
  const bool by_parts = scope_ == &model_.whole() && !model_.parts().empty();
  std::fill(part_stale_.begin(), part_stale_.end(), 0);
  std::fill(part_probed_.begin(), part_probed_.end(), 0);
  bool at_zero = false;
  bool changed = false;
  bool whole_stale = after_reset;
  // Through plain pointers: a part marked stale is a char written, which may alias any vector's
  // insides and would have them all read again at every function.
  double* const modes = run_.modes().data();
  const double* const functions = crossing_functions_.data();
  const char* const sliding = sliding_.data();
  for (int i : scope_->functions) {
    const double mode = sliding[i] ? 0.0 : Sgn(functions[i]);
    at_zero = at_zero || (!sliding[i] && functions[i] == 0);
    if (mode == modes[i]) continue;
    changed = true;
    modes[i] = mode;
    if (!by_parts) continue;
    const int part = model_.part_of_function(i);
    if (part < 0) {
      whole_stale = true;
    } else {
      part_stale_[part] = 1;
    }
  }
  // New modes at the point last evaluated: its cached outputs were computed with the old ones,
  // and a probe starts from it.
  if (changed) outputs_valid_ = false;
  // A probe evaluates elsewhere, so the outputs at (time, x_) are due again after it.
  if (after_reset) {
    ProbeDirections(time, 10 * config_.event_tolerance, true);
  } else if (at_zero) {
    whole_stale = !ProbeDirections(time, config_.event_tolerance, false) || whole_stale;
  }
  if (!changed && !after_reset && !at_zero) return;
  if (by_parts && !whole_stale) {
    EvaluatePartsAgain(time);
  } else {
    outputs_valid_ = outputs_valid_ && !changed;
    Evaluate(time, x_);
  }
}

// After new modes part by part: the parts marked stale and not probed (a probe leaves its part
// evaluated at (time, x_) already) are evaluated again alone, and then the whole model's
// outputs at (time, x_) are all there, every other part's untouched since it was evaluated there.
void Simulator::EvaluatePartsAgain(double time) {
  for (size_t part = 0; part < part_stale_.size(); ++part) {
    if (!part_stale_[part] || part_probed_[part]) continue;
    scope_ = &model_.parts()[part];
    outputs_valid_ = false;
    Evaluate(time, x_);
  }
  scope_ = &model_.whole();
  MarkEvaluated(time);
}

// The signal buffer holds the outputs of the whole model at (time, x_).
void Simulator::MarkEvaluated(double time) {
  outputs_valid_ = true;
  evaluated_time_ = time;
  std::copy(x_.begin(), x_.end(), evaluated_state_.begin());
}

// A function exactly at zero (a threshold on the step grid, a Step at its switch time) takes the
// sign it has `delta` later, reached by one Euler step with its mode at 0: the side it moves to,
// decided by what it does after this instant, not by where the step boundary fell. A function
// that stays at zero keeps mode 0, and leaving zero is then a crossing (Crossed). With `every`,
// all functions that are not sliding take their sign at time + delta.
//
// In a model of parts, each part with a function at zero is probed alone and evaluated again at
// (time, x_), so that a limit held in one part (its function at zero at every step's end) costs
// the others nothing; then ProbeDirections returns true. A function of time alone at zero (a
// Step at its switch), or `every`, probes the whole model.
bool Simulator::ProbeDirections(double time, double delta, bool every) {
  if (every || scope_ != &model_.whole() || model_.parts().empty()) {
    ProbeScope(time, delta, every);
    return false;
  }
  for (int i : model_.whole().functions) {
    if (sliding_[i] || crossing_functions_[i] != 0) continue;
    const int part = model_.part_of_function(i);
    if (part < 0) {
      ProbeScope(time, delta, false);
      return false;
    }
    part_probed_[part] = 1;
  }
  for (size_t part = 0; part < part_probed_.size(); ++part) {
    if (!part_probed_[part]) continue;
    scope_ = &model_.parts()[part];
    outputs_valid_ = false;
    ProbeScope(time, delta, false);
    outputs_valid_ = false;
    Evaluate(time, x_);
  }
  scope_ = &model_.whole();
  return true;
}

void Simulator::ProbeScope(double time, double delta, bool every) {
  Evaluate(time, x_);
  EvaluateRates(probe_rate_.data());
  EulerProbeState(delta);
  Evaluate(time + delta, probe_state_);
  EvaluateFunctions(probe_functions_.data());
  std::vector<double>& modes = run_.modes();
  for (int i : scope_->functions) {
    if (!sliding_[i] && (every || crossing_functions_[i] == 0)) {
      modes[i] = Sgn(probe_functions_[i]);
    }
  }
}

// The reset maps of the blocks whose modes changed at `time`, applied to x_. Ends the run with a
// diagnostic when one block resets again and again with ever shorter gaps (Zeno behaviour: a
// ball bouncing ever faster), which would otherwise advance time by less and less.
bool Simulator::ResetStates(double time) {
  // Gaps shorter than this, kZenoResets times in a row, are taken for an accumulation of events:
  // long before the gaps reach the tolerance itself, where the located brackets no longer tell
  // one event from the next.
  constexpr double kZenoGapInTolerances = 1000;
  const double zeno_gap = kZenoGapInTolerances * config_.event_tolerance;
  constexpr int kZenoResets = 10;
  const std::vector<int>& leaves = model_.reset_leaves();
  bool any = false;
  for (int k : scope_->resets) {
    if (!model_.ModesChanged(run_, leaves[k])) continue;
    if (!model_.ResetState(run_, leaves[k], x_.data(), scratch_.data())) continue;
    any = true;
    quick_resets_[k] = time - last_reset_[k] < zeno_gap ? quick_resets_[k] + 1 : 0;
    last_reset_[k] = time;
    if (quick_resets_[k] >= kZenoResets) {
      throw SimulationError(
          "Zeno behaviour: block '" + model_.block_name(leaves[k]) + "' reset its state " +
              std::to_string(kZenoResets + 1) + " times in a row, each within " +
              FormatNumber(kZenoGapInTolerances) + " event tolerances of the last, at t = " +
              FormatNumber(time) + "; its events accumulate and the run cannot pass them",
          time);
    }
  }
  return any;
}

// With the functions evaluated at a point of the current step: has function i left the side of
// its held mode? A function held at mode 0 off a slide was exactly at zero and heading nowhere:
// any side it reaches is a crossing.
inline bool Simulator::Crossed(int i) const {
  if (sliding_[i]) return false;
  const double mode = run_.modes()[i];
  const double function = crossing_functions_[i];
  // Sgn(function) against the mode, without making the sign: NaN has no side.
  if (mode == 0) return function > 0 || function < 0;
  return mode > 0 ? function < 0 : function > 0;
}

bool Simulator::AnyCrossed() const {
  for (int i : scope_->functions) {
    if (Crossed(i)) return true;
  }
  return false;
}

// AnyCrossed() at a step's end, which also tells (modes_hold_) whether every function is
// strictly on the side of its mode and none slides: then the settling there keeps every mode. A
// function held at mode 0, at an exact zero or NaN would take a new mode or be probed.
bool Simulator::CrossedAtStepEnd() {
  modes_hold_ = false;
  bool hold = true;
  const double* const modes = run_.modes().data();
  for (int i : scope_->functions) {
    if (Crossed(i)) return true;
    hold = hold && !sliding_[i] && modes[i] * crossing_functions_[i] > 0;
  }
  modes_hold_ = hold;
  return false;
}

// Whether a function has crossed at `time` inside the step, on the cheap interpolant or on the
// method's own state there.
bool Simulator::CrossedAt(double time, bool interpolated) {
  if (interpolated) {
    stepper_->InterpolatedStateAt(time, scratch_, scope_->states);
    method_state_time_ = kNever;
  } else {
    stepper_->StateAt(time, scratch_);
    method_state_time_ = time;
  }
  Evaluate(time, scratch_);
  EvaluateFunctions(crossing_functions_.data());
  return AnyCrossed();
}

// Narrows [before, after], no function crossed at `before` and one at `after`, by bisection to
// no wider than event_tolerance.
void Simulator::Bisect(double& before, double& after, bool interpolated) {
  while (after - before > config_.event_tolerance) {
    const double middle = 0.5 * (before + after);
    if (middle <= before || middle >= after) break;  // the bracket is down to adjacent doubles
    (CrossedAt(middle, interpolated) ? after : before) = middle;
  }
}

// The earliest time at which a function has crossed, as the right end of a bracket no wider
// than event_tolerance: bisection on the step's cheap interpolant
// (Stepper::InterpolatedStateAt), then the bracket's ends checked on the method's own states;
// where the two disagree, bisection on the method's states from there.
double Simulator::LocateCrossing(double from, double to) {
  method_state_time_ = kNever;
  double before = from, after = to;
  Bisect(before, after, true);
  if (before > from && CrossedAt(before, false)) {
    after = before;
    before = from;
    Bisect(before, after, false);
  } else if (after < to && !CrossedAt(after, false)) {
    before = after;
    after = to;
    Bisect(before, after, false);
  }
  // The step is cut at the bracket's right end with the method's own state there (which the
  // check of the bracket's end may have left in scratch_ already).
  if (method_state_time_ != after) stepper_->StateAt(after, scratch_);
  CopyScopeStates(scratch_, x_);
  Evaluate(after, x_);
  EvaluateFunctions(crossing_functions_.data());
  const std::vector<int>& functions = scope_->functions;
  located_function_ =
      *std::find_if(functions.begin(), functions.end() - 1, [this](int i) { return Crossed(i); });
  // A function that switched at the step's start and is back across at once may be sliding
  // along its surface: it is when, with the mode of the side it is back on, it heads across
  // again, so that with either mode it heads for the other side. (A switch to the wrong side, a
  // rounding residue just past zero, comes back across and then stays: no slide.) A state
  // reset at the start explains an immediate return (a bounce), so it does not count.
  if (after - from <= 2 * config_.event_tolerance && !reset_) {
    for (int i : functions) {
      if (may_slide_[i] && switched_[i] && Crossed(i)) sliding_[i] = HeadsBack(i, after);
    }
  }
  return after;
}

// With function i's mode set to the side it is on at (time, x_), does it head back across: is
// its rate, over one Euler step of an event tolerance (as ProbeDirections), of the other sign?
// The rate, not the value: just past its zero, a function's value says nothing of where it goes.
// Leaves every mode as it was.
bool Simulator::HeadsBack(int i, double time) {
  std::vector<double>& modes = run_.modes();
  const double held = modes[i];
  const double side = Sgn(crossing_functions_[i]);
  modes[i] = side;
  outputs_valid_ = false;
  Evaluate(time, x_);
  EvaluateFunctions(probe_functions_.data());
  const double now = probe_functions_[i];
  EvaluateRates(probe_rate_.data());
  const double delta = config_.event_tolerance;
  EulerProbeState(delta);
  Evaluate(time + delta, probe_state_);
  EvaluateFunctions(probe_functions_.data());
  modes[i] = held;
  outputs_valid_ = false;
  return Sgn(probe_functions_[i] - now) == -side;
}

// Whether the parts whose functions crossed in the step that ends at `to` may each be stepped
// past their events alone (StepCrossedPartsPast): the model has parts, the solver steps on a
// fixed grid (an adaptive step is chosen for every state at once), no log row falls inside the
// step (a row needs every part at its time), no crossed part has a workspace (those advance at
// every major step of the whole model), and no step profile is taken (it records the whole
// model's steps).
bool Simulator::CrossedPartsMayStepAlone(double to) const {
  if (model_.parts().empty() || profile_ || !stepper_->steps_on_grid() ||
      config_.output_step <= 0 || next_output_time_ < to - config_.event_tolerance) {
    return false;
  }
  for (int i : model_.whole().functions) {
    if (!Crossed(i)) continue;
    const int part = model_.part_of_function(i);
    if (part < 0 || !part_may_step_alone_[part]) return false;
  }
  return true;
}

// Each part with a crossing in the step from `from` to `to` is taken past its events alone: its
// crossing located, the part settled there (new modes and reset maps; there is no sample hit
// inside a step) and stepped on to `to`, as often as it crosses again, while every other part
// keeps the step the whole model took. So an event costs evaluations of its own part only, and
// each part runs exactly as it would in a diagram of its own. Leaves x_ at `to`; the whole
// model settles there next, as after any step.
void Simulator::StepCrossedPartsPast(double from, double to) {
  step_end_ = stepper_->state();
  std::fill(part_crossed_.begin(), part_crossed_.end(), 0);
  for (int i : model_.whole().functions) {
    if (Crossed(i)) part_crossed_[model_.part_of_function(i)] = 1;
  }
  // A part that did not cross ended its step uncut, and so did the functions of time alone:
  // their slides are over, as after any such step.
  for (int i : model_.whole().functions) {
    const int part = model_.part_of_function(i);
    if (part < 0 || !part_crossed_[part]) sliding_[i] = 0;
  }
  // Every part starts from the settling at `from`, whatever an earlier part did since.
  const bool reset_at_from = reset_;
  bool first = true;
  for (size_t part = 0; part < part_crossed_.size(); ++part) {
    if (!part_crossed_[part]) continue;
    scope_ = &model_.parts()[part];
    outputs_valid_ = false;
    reset_ = reset_at_from;
    // The stepper holds the whole model's step, which is the first part's too; a later part
    // takes its step again alone (x_ holds every state at `from` but the earlier parts').
    if (!first) {
      stepper_->Reset(from, x_);
      stepper_->Step(to);
    }
    first = false;
    double start = from;
    for (;;) {
      const double cut = LocateCrossing(start, to);
      ++stats_.events;
      if (cut >= to) break;
      Evaluate(cut, x_);
      SettleModes(cut, false);
      ++stats_.steps;
      stepper_->Reset(cut, x_);
      stepper_->Step(to);
      start = cut;
      Evaluate(to, stepper_->state());
      EvaluateFunctions(crossing_functions_.data());
      if (!AnyCrossed()) {
        CopyScopeStates(stepper_->state(), x_);
        for (int i : scope_->functions) sliding_[i] = 0;
        break;
      }
    }
    CopyScopeStates(x_, step_end_);
    // The part's outputs at (to, its state there), where the others' are from the whole
    // model's step.
    Evaluate(to, x_);
  }
  scope_ = &model_.whole();
  x_ = step_end_;
  MarkEvaluated(to);
}

void Simulator::AdvanceOutputGrid() {
  ++next_output_;
  next_output_time_ = output_grid_.At(next_output_);
}

// Output-grid points strictly inside the step that ends at `time`, from the interpolant.
void Simulator::RecordGridPointsBefore(double time) {
  if (config_.output_step <= 0) return;
  for (;;) {
    const double grid = next_output_time_;
    if (grid >= time - config_.event_tolerance) return;
    stepper_->StateAt(grid, scratch_);
    Evaluate(grid, scratch_);
    Record(grid);
    AdvanceOutputGrid();
  }
}

// The ports no input reads are computed here only, at the rows they are logged at, and only
// those logged or declared a performance index.
void Simulator::Record(double time) {
  model_.EvaluateOutputSteps(run_, row_outputs_);
  CheckFiniteSignals(time);
  const std::vector<double>& signals = run_.signals();
  for (size_t k = 0; k < log_offsets_.size(); ++k) log_row_[k] = signals[log_offsets_[k]];
  log_.Append(time, log_row_.data());
}

void Simulator::CheckFinite() {
  for (size_t i = 0; i < x_.size(); ++i) {
    if (std::isfinite(x_[i])) continue;
    std::string message = model_.DescribeContinuousState(static_cast<int>(i)) + " is " +
                          FormatNumber(x_[i]) + " at t = " + FormatNumber(time_);
    if (non_finite_signal_ >= 0) {
      message = model_.DescribeSignal(non_finite_signal_) +
                " became non-finite at t = " + FormatNumber(non_finite_time_) +
                ", inside the step to t = " + FormatNumber(time_) + "; it made " + message;
    }
    throw SimulationError(message, time_);
  }
  CheckFiniteSignals(time_);
  // A trial point the solver threw away does not count.
  non_finite_signal_ = -1;
}

void Simulator::CheckFiniteSignals(double time) const {
  if (const int signal = model_.FirstNonFiniteOutput(run_); signal >= 0) {
    throw SimulationError(model_.DescribeSignal(signal) + " is " +
                              FormatNumber(run_.signals()[signal]) +
                              " at t = " + FormatNumber(time),
                          time);
  }
}

void Simulator::ReportUnderflow(double time, double step) {
  // Name the state whose derivative is largest relative to its tolerance: the one the error
  // control cannot follow.
  Evaluate(time, x_);
  scratch_.assign(x_.size(), 0.0);
  EvaluateRates(scratch_.data());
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

void Simulator::ReportStalledTime(double time, double limit) {
  throw SimulationError("time cannot advance at t = " + FormatNumber(time) +
                            ": the next step (to " + FormatNumber(limit) +
                            ", the next sample hit, block time event or " +
                            "stop) ends where it starts",
                        time);
}

RunStats Simulator::Run() {
  const auto wall_start = std::chrono::steady_clock::now();
  Start();
  const double progress_interval = (config_.stop - config_.start) / 100;
  double next_progress = config_.start + progress_interval;
  // A step ending this close to stop is the run's last: rounding in a sample hit or a grid time
  // leaves no sliver step. Never more than a small part of the span (a run far from t = 0).
  const double end_tolerance = std::min(1e-12 * std::max(1.0, std::abs(config_.stop)),
                                        1e-6 * (config_.stop - config_.start));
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
    // Guards against a block's time event that rounds to the time it follows.
    if (!(to > from)) ReportStalledTime(from, limit);
    const int limiting_state = profile_ ? LimitingState() : -1;
    bool restart = false;
    if (model_.num_zero_crossings() > 0) {
      Evaluate(to, stepper_->state());
      EvaluateFunctions(crossing_functions_.data());
      // Uncrossed, the functions are those the settling at `to` would compute again.
      functions_current_ = !CrossedAtStepEnd();
      if (!functions_current_) {
        restart = true;
        if (CrossedPartsMayStepAlone(to)) {
          StepCrossedPartsPast(from, to);
        } else {
          to = LocateCrossing(from, to);
          ++stats_.events;
          if (profile_) profile_->events.push_back({to, function_leaf_[located_function_]});
        }
      }
    }
    RecordGridPointsBefore(to);
    if (!restart) {
      x_ = stepper_->state();
      std::fill(sliding_.begin(), sliding_.end(), 0);
    }
    time_ = to;
    restart = SettleAt(time_, false) || restart;
    CheckFinite();
    if (restart) stepper_->Reset(time_, x_);
    ++stats_.steps;
    if (profile_) {
      const long rejected = stepper_->rejected_steps();
      profile_->steps.push_back(
          {time_, time_ - from, static_cast<int>(rejected - profiled_rejections_), limiting_state});
      profiled_rejections_ = rejected;
    }
    if (config_.output_step <= 0) {
      Record(time_);
    } else if (std::abs(next_output_time_ - time_) <= config_.event_tolerance) {
      Record(time_);
      AdvanceOutputGrid();
    }
    // Also every kProgressSteps steps, so that a run crawling through tiny steps still reaches
    // the callback (where a timeout or an interrupt stops it).
    if (progress_ && (time_ >= next_progress || stats_.steps % kProgressSteps == 0)) {
      progress_(time_);
      next_progress = time_ + progress_interval;
    }
  }
  // The run's last value is logged even when the output grid does not divide the run.
  if (log_.times().back() != time_) Record(time_);
  // Every port holds its value at the run's end (SignalValue), the ones nothing logs included.
  model_.EvaluateOutputSteps(run_, model_.unread_outputs());
  stats_.rejected_steps = stepper_->rejected_steps() - rejected_before_;
  stats_.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats_;
}

double Simulator::SignalValue(const SignalSlot& slot, int element) const {
  return run_.signals().at(slot.offset + element);
}

}  // namespace blocksim
