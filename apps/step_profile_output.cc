#include "apps/step_profile_output.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/time_grid.h"

namespace blocksim {
namespace {

using Json = nlohmann::ordered_json;

// The key of the largest count, or -1 for none.
int MostCounted(const std::map<int, long>& counts) {
  int most = -1;
  long largest = 0;
  for (const auto& [key, count] : counts) {
    if (count > largest) {
      most = key;
      largest = count;
    }
  }
  return most;
}

Json StepSizes(const StepProfile& profile) {
  std::vector<double> sizes;
  sizes.reserve(profile.steps.size());
  for (const ProfiledStep& step : profile.steps) sizes.push_back(step.size);
  if (sizes.empty()) return {{"min", nullptr}, {"median", nullptr}, {"max", nullptr}};
  std::sort(sizes.begin(), sizes.end());
  const size_t n = sizes.size();
  const double median = n % 2 ? sizes[n / 2] : 0.5 * (sizes[n / 2 - 1] + sizes[n / 2]);
  return {{"min", sizes.front()}, {"median", median}, {"max", sizes.back()}};
}

Json EventsByBlock(const StepProfile& profile, const CompiledModel& model) {
  Json blocks = Json::object();
  for (const ProfiledEvent& event : profile.events) {
    Json& entry = blocks[model.block_name(event.block)];
    if (entry.is_null()) entry = {{"count", 0}, {"first", event.time}, {"last", event.time}};
    entry["count"] = entry["count"].get<long>() + 1;
    entry["last"] = event.time;
  }
  return blocks;
}

Json LimitingStates(const StepProfile& profile, const CompiledModel& model) {
  std::map<int, long> counts;
  for (const ProfiledStep& step : profile.steps) {
    if (step.limiting_state >= 0) ++counts[step.limiting_state];
  }
  std::vector<std::pair<int, long>> ranked(counts.begin(), counts.end());
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  Json states = Json::array();
  for (const auto& [state, steps] : ranked) {
    states.push_back({{"state", model.DescribeContinuousState(state)}, {"steps", steps}});
  }
  return states;
}

struct Bin {
  long steps = 0;
  long rejected = 0;
  long events = 0;
  double min_step = INFINITY;
  double max_step = 0;
  std::map<int, long> limiting;
};

Json Table(const StepProfile& profile, const CompiledModel& model, const SimulatorConfig& config) {
  const double width = (config.stop - config.start) / kStepProfileBins;
  auto bin_of = [&](double time) {
    const auto bin = static_cast<int>(std::ceil((time - config.start) / width)) - 1;
    return std::clamp(bin, 0, kStepProfileBins - 1);
  };
  const TimeGrid edges(config.start, width);
  std::vector<Bin> bins(kStepProfileBins);
  for (const ProfiledStep& step : profile.steps) {
    Bin& bin = bins[bin_of(step.time)];
    ++bin.steps;
    bin.rejected += step.rejected;
    bin.min_step = std::min(bin.min_step, step.size);
    bin.max_step = std::max(bin.max_step, step.size);
    if (step.limiting_state >= 0) ++bin.limiting[step.limiting_state];
  }
  for (const ProfiledEvent& event : profile.events) ++bins[bin_of(event.time)].events;
  Json rows = Json::array();
  for (int k = 0; k < kStepProfileBins; ++k) {
    const Bin& bin = bins[k];
    const int limiting = MostCounted(bin.limiting);
    rows.push_back({edges.At(k), edges.At(k + 1), bin.steps, bin.rejected, bin.events,
                    bin.steps ? Json(bin.min_step) : Json(),
                    bin.steps ? Json(bin.max_step) : Json(),
                    limiting >= 0 ? Json(model.DescribeContinuousState(limiting)) : Json()});
  }
  return {{"columns",
           {"from", "to", "steps", "rejected_steps", "events", "min_step", "max_step",
            "limiting_state"}},
          {"rows", std::move(rows)}};
}

}  // namespace

Json StepProfileJson(const StepProfile& profile, const CompiledModel& model,
                     const SimulatorConfig& config) {
  long rejected = 0;
  for (const ProfiledStep& step : profile.steps) rejected += step.rejected;
  Json json;
  json["steps"] = profile.steps.size();
  json["rejected_steps"] = rejected;
  json["events"] = profile.events.size();
  json["step_size"] = StepSizes(profile);
  json["events_by_block"] = EventsByBlock(profile, model);
  json["limiting_states"] = LimitingStates(profile, model);
  json["table"] = Table(profile, model, config);
  return json;
}

renderer::Figure StepProfileFigure(const StepProfile& profile, const std::string& diagram) {
  renderer::Figure figure{.width = kStepProfileFigureWidth,
                          .height = kStepProfileFigureHeight,
                          .title = diagram + ": step profile"};
  renderer::Axes& axes = figure.axes.emplace_back();
  axes.x_label = "time [s]";
  axes.y_label = "log10 step size [s]";
  renderer::Series steps{.label = "accepted step", .color = "tab:blue", .width = 1.5};
  steps.x.reserve(profile.steps.size());
  steps.y.reserve(profile.steps.size());
  for (const ProfiledStep& step : profile.steps) {
    steps.x.push_back(step.time);
    steps.y.push_back(std::log10(step.size));
  }
  // Each located event as a short vertical tick at the bottom of the step sizes.
  double lowest = INFINITY, highest = -INFINITY;
  for (const double y : steps.y) {
    lowest = std::min(lowest, y);
    highest = std::max(highest, y);
  }
  axes.series.push_back(std::move(steps));
  if (!profile.events.empty()) {
    const double tick = 0.05 * std::max(highest - lowest, 1.0);
    renderer::Series events{.label = "located event", .color = "tab:red", .width = 1.5};
    for (const ProfiledEvent& event : profile.events) {
      events.x.insert(events.x.end(), {event.time, event.time, NAN});
      events.y.insert(events.y.end(), {lowest - tick, lowest, NAN});
    }
    axes.series.push_back(std::move(events));
  }
  return figure;
}

}  // namespace blocksim
