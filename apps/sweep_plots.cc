#include "apps/sweep_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "apps/band_series.h"
#include "apps/envelope.h"
#include "apps/histogram.h"
#include "apps/sweep_statistics.h"
#include "renderer/color.h"

namespace blocksim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Member i's colour, the same in every figure of a sweep; `alpha` for a band.
std::string MemberColor(size_t member, int alpha = 255) {
  const renderer::Color color = renderer::Tab10()[member % renderer::Tab10().size()];
  char text[10];
  std::snprintf(text, sizeof text, "#%02x%02x%02x%02x", color.r, color.g, color.b, alpha);
  return text;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// "itae_*_perturbed" reads "ITAE perturbed": the index kind, as the paper writes it, and the rest.
std::string IndexTitle(const NameGroup& group) {
  std::string title = group.Words(" ");
  for (char& c : title) {
    if (c == ' ') break;
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return title;
}

double IndexValue(const RunRecord& run, const std::string& name) {
  for (const auto& [index, value] : run.indices) {
    if (index == name) return value;
  }
  return kNaN;
}

std::vector<double> FiniteValues(const std::vector<const RunRecord*>& runs,
                                 const std::string& name) {
  std::vector<double> values;
  for (const RunRecord* run : runs) {
    const double value = IndexValue(*run, name);
    if (std::isfinite(value)) values.push_back(value);
  }
  return values;
}

renderer::Axes HistogramAxes(const std::string& name, const std::string& label,
                             const std::string& x_label, size_t member,
                             const std::vector<const RunRecord*>& runs) {
  renderer::Axes axes{
      .x_label = x_label, .y_label = "runs", .legend = renderer::LegendLocation::kNone};
  axes.y_range.min = 0;
  const std::vector<double> values = FiniteValues(runs, name);
  if (values.empty()) {
    axes.title = label + ": no finite value";
    return axes;
  }
  const Statistics statistics = Describe(values);
  if (statistics.min == statistics.max) {
    axes.title =
        label + ": all " + std::to_string(statistics.count) + " equal " + Number(statistics.min);
    axes.series.push_back({.x = {statistics.min, statistics.min},
                           .y = {0, static_cast<double>(statistics.count)},
                           .color = MemberColor(member)});
    return axes;
  }
  axes.title = label + ": mean " + Number(statistics.mean) + ", std " + Number(statistics.std) +
               ", n = " + std::to_string(statistics.count);
  const Histogram histogram = MakeHistogram(values);
  // Bin i is the step from (edges[i], counts[i]) to (edges[i + 1], counts[i]).
  std::vector<double> x;
  std::vector<double> top;
  for (size_t i = 0; i < histogram.counts.size(); ++i) {
    x.insert(x.end(), {histogram.edges[i], histogram.edges[i + 1]});
    top.insert(top.end(), 2, histogram.counts[i]);
  }
  axes.series.push_back(
      BandSeries(x, std::vector<double>(x.size(), 0.0), top, MemberColor(member, 0x55), ""));
  renderer::Series outline{.color = MemberColor(member), .width = 1.5};
  outline.x = {x.front()};
  outline.y = {0};
  outline.x.insert(outline.x.end(), x.begin(), x.end());
  outline.y.insert(outline.y.end(), top.begin(), top.end());
  outline.x.push_back(x.back());
  outline.y.push_back(0);
  axes.series.push_back(std::move(outline));
  return axes;
}

}  // namespace

std::string GridPointLabel(const StudyDefinition& study, const RunPoint& point) {
  size_t grid_parameters = 0;
  for (const Grid& grid : study.grids) grid_parameters += grid.parameters.size();
  std::string label;
  for (size_t i = 0; i < grid_parameters && i < point.values.size(); ++i) {
    if (!label.empty()) label += ", ";
    label += point.values[i].first + " = " + Number(point.values[i].second);
  }
  return label;
}

bool IsGeometric(const std::vector<double>& values) {
  if (values.size() < 3 || values[0] <= 0) return false;
  const double ratio = values[1] / values[0];
  if (std::abs(ratio - 1) <= 1e-9) return false;
  for (size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > 0) || std::abs(values[i] / values[i - 1] - ratio) > 1e-9 * ratio) {
      return false;
    }
  }
  return true;
}

renderer::Figure IndexSweepFigure(const NameGroup& group, const GridParameter& parameter,
                                  const std::vector<const RunRecord*>& runs,
                                  const std::string& title) {
  const bool logarithmic = IsGeometric(parameter.values);
  std::vector<std::vector<const RunRecord*>> by_point(parameter.values.size());
  bool several = false;
  for (const RunRecord* run : runs) {
    auto& point = by_point[static_cast<size_t>(run->point.grid_point)];
    point.push_back(run);
    several = several || point.size() > 1;
  }
  std::vector<double> x;
  for (const double value : parameter.values) x.push_back(logarithmic ? std::log10(value) : value);

  renderer::Figure figure{.width = 1400, .height = 850, .title = title};
  renderer::Axes& axes = figure.axes.emplace_back();
  axes.title = IndexTitle(group) + " against " + parameter.name;
  if (several) axes.title += " (mean over each point's runs; dashed: min and max)";
  axes.x_label = logarithmic ? "log10(" + parameter.name + ")" : parameter.name;
  axes.y_label = IndexTitle(group);
  for (size_t m = 0; m < group.names.size(); ++m) {
    renderer::Series mean{.label = group.labels[m], .color = MemberColor(m)};
    renderer::Series low{.color = MemberColor(m), .width = 1, .dash = renderer::DashStyle::kDashed};
    renderer::Series high = low;
    for (size_t g = 0; g < by_point.size(); ++g) {
      const std::vector<double> values = FiniteValues(by_point[g], group.names[m]);
      const bool empty = values.empty();
      const Statistics statistics = empty ? Statistics{} : Describe(values);
      mean.y.push_back(empty ? kNaN : statistics.mean);
      low.y.push_back(empty ? kNaN : statistics.min);
      high.y.push_back(empty ? kNaN : statistics.max);
    }
    mean.x = low.x = high.x = x;
    axes.series.push_back(std::move(mean));
    if (several) {
      axes.series.push_back(std::move(low));
      axes.series.push_back(std::move(high));
    }
  }
  return figure;
}

renderer::Figure IndexHistogramFigure(const NameGroup& group,
                                      const std::vector<GridPointRuns>& points,
                                      const std::string& title) {
  const int columns = static_cast<int>(group.names.size());
  const int rows = static_cast<int>(points.size());
  renderer::Figure figure{.width = std::max(1200, 750 * columns),
                          .height = 120 + 520 * rows,
                          .rows = rows,
                          .cols = columns,
                          .title = title};
  for (int row = 0; row < rows; ++row) {
    const GridPointRuns& point = points[static_cast<size_t>(row)];
    for (int col = 0; col < columns; ++col) {
      const auto m = static_cast<size_t>(col);
      const std::string label =
          point.label.empty() ? group.labels[m] : point.label + ", " + group.labels[m];
      renderer::Axes axes = HistogramAxes(group.names[m], label, IndexTitle(group), m, point.runs);
      axes.row = row;
      axes.col = col;
      figure.axes.push_back(std::move(axes));
    }
  }
  return figure;
}

renderer::Figure EnvelopeFigure(const NameGroup& group, const std::vector<const RunRecord*>& runs,
                                const std::string& title) {
  std::vector<const SignalLog*> logs;
  for (const RunRecord* run : runs) logs.push_back(&run->signals);
  std::vector<Envelope> envelopes;
  double low = INFINITY;
  double high = -INFINITY;
  for (const std::string& name : group.names) {
    const Envelope& envelope = envelopes.emplace_back(SignalEnvelope(logs, name));
    for (size_t i = 0; i < envelope.min.size(); ++i) {
      low = std::min(low, envelope.min[i]);
      high = std::max(high, envelope.max[i]);
    }
  }
  // The same y limits in every panel, so that the members' spreads compare at a glance.
  const double margin = high > low ? 0.05 * (high - low) : 0.05 * std::max(1.0, std::abs(high));

  const int rows = static_cast<int>(group.names.size());
  renderer::Figure figure{.width = 1600, .height = 120 + 480 * rows, .rows = rows, .title = title};
  for (int row = 0; row < rows; ++row) {
    const auto m = static_cast<size_t>(row);
    const Envelope& envelope = envelopes[m];
    std::vector<double> plus;
    std::vector<double> minus;
    for (size_t i = 0; i < envelope.mean.size(); ++i) {
      plus.push_back(envelope.mean[i] + envelope.std[i]);
      minus.push_back(envelope.mean[i] - envelope.std[i]);
    }
    renderer::Axes& axes = figure.axes.emplace_back();
    axes.row = row;
    axes.title = group.names[m] + " over " + std::to_string(envelope.runs) + " runs";
    axes.x_label = "t [s]";
    axes.y_label = group.names[m];
    if (low <= high) axes.y_range = {.min = low - margin, .max = high + margin};
    axes.series.push_back(
        BandSeries(envelope.time, envelope.min, envelope.max, MemberColor(m, 0x50), "min to max"));
    axes.series.push_back(
        {.x = envelope.time, .y = envelope.mean, .label = "mean", .color = MemberColor(m)});
    const renderer::Series spread{.x = envelope.time,
                                  .y = plus,
                                  .label = "mean \u00b1 std",
                                  .color = "#000000",
                                  .width = 1,
                                  .dash = renderer::DashStyle::kDashed};
    axes.series.push_back(spread);
    axes.series.push_back(spread);
    axes.series.back().y = minus;
    axes.series.back().label.clear();
  }
  return figure;
}

}  // namespace blocksim
