#pragma once
// `blocksim run --step-profile`: where an adaptive run's steps went (core/step_profile.h), as
// metrics.json's "step_profile" and as the figure step_profile.png. Keys of "step_profile":
//   steps, rejected_steps, events       totals, equal to the run's
//   step_size {min, median, max}        over the accepted steps [s]
//   events_by_block {block: {count, first, last}}   located events per block, with their times
//   limiting_states [{state, steps}]    the states that limited steps, most steps first
//   table {columns, rows}               the span in kStepProfileBins equal intervals, one row
//                                       each: from, to, steps, rejected_steps, events, min_step,
//                                       max_step, limiting_state (the state that limited most of
//                                       the interval's steps, or null)
// A step counts in the interval that holds its end; limiting states need an error estimate
// (dopri5, cash_karp54, rosenbrock4), so fixed-step runs report none.

#include <nlohmann/json.hpp>
#include <string>

#include "core/compiled_model.h"
#include "core/simulator_config.h"
#include "core/step_profile.h"
#include "renderer/figure.h"

namespace blocksim {

inline constexpr int kStepProfileBins = 50;
inline constexpr const char* kStepProfileFigure = "step_profile.png";
// Its size in pixels.
inline constexpr int kStepProfileFigureWidth = 1600;
inline constexpr int kStepProfileFigureHeight = 800;

nlohmann::ordered_json StepProfileJson(const StepProfile& profile, const CompiledModel& model,
                                       const SimulatorConfig& config);

// Step size against time, the step size on a log10 axis, with the located events marked.
renderer::Figure StepProfileFigure(const StepProfile& profile, const std::string& diagram);

}  // namespace blocksim
