#include "renderer/legend_layout.h"

#include <algorithm>
#include <limits>

#include "renderer/geometry.h"
#include "renderer/panel_layout.h"

namespace blocksim::renderer {
namespace {

// Where a box sits in the free area, as fractions of the slack (0 = left/top, 1 = right/bottom).
struct Placement {
  double fx;
  double fy;
};

constexpr Placement kUpperRight{1, 0}, kUpperLeft{0, 0}, kLowerLeft{0, 1}, kLowerRight{1, 1};
// matplotlib's "best" candidates in its order: the corners, then the edge middles, then centre.
constexpr Placement kCandidates[] = {kUpperRight, kUpperLeft, kLowerLeft, kLowerRight, {1, 0.5},
                                     {0, 0.5},    {0.5, 1},   {0.5, 0},   {0.5, 0.5}};
// When each of those hides data, the places between them, in tenths of the slack: in Fig. 6(b)
// the corners hold the curves' start and the reference, the middles touch the inset, and the
// free area lies between.
constexpr int kFinerSteps = 10;

Rect Place(const Rect& area, double width, double height, Placement placement) {
  const double left = area.left + placement.fx * (area.width() - width);
  const double top = area.top + placement.fy * (area.height() - height);
  return {left, top, left + width, top + height};
}

// The corner a fixed location names; nothing for "best".
std::optional<Placement> FixedPlacement(LegendLocation location) {
  switch (location) {
    case LegendLocation::kUpperRight:
      return kUpperRight;
    case LegendLocation::kUpperLeft:
      return kUpperLeft;
    case LegendLocation::kLowerLeft:
      return kLowerLeft;
    case LegendLocation::kLowerRight:
      return kLowerRight;
    case LegendLocation::kBest:
    case LegendLocation::kNone:
      break;
  }
  return std::nullopt;
}

constexpr double kObstacleCost = 1e9;

// An inset, the rectangle it zooms and the lines joining them are obstacles: a legend over them
// would hide what the inset shows, or where it comes from.
double Cost(const Rect& box, const PanelLayout& main, const std::vector<InsetLayout>& insets) {
  double cost = DataCovered(box, main);
  for (const InsetLayout& inset : insets) {
    if (OverlapArea(box, inset.backdrop) > 0) cost += kObstacleCost;
    if (OverlapArea(box, inset.source) > 0) cost += kObstacleCost;
    for (const auto& [from, to] : inset.connectors) {
      if (SegmentIntersectsRect(from, to, box)) cost += kObstacleCost;
    }
  }
  return cost;
}

}  // namespace

std::optional<LegendLayout> LayoutLegend(const Axes& axes, const std::vector<LineStyle>& styles,
                                         const PanelLayout& main,
                                         const std::vector<InsetLayout>& insets, const Theme& theme,
                                         const TextMeasurer& measurer) {
  std::vector<std::size_t> entries;
  for (std::size_t s = 0; s < axes.series.size(); ++s) {
    if (!axes.series[s].label.empty()) entries.push_back(s);
  }
  if (axes.legend == LegendLocation::kNone || entries.empty()) return std::nullopt;

  const double font = theme.legend_font;
  const LineMetrics line = measurer.Line(font);
  const double row_height = line.ascender + line.descender;
  double text_width = 0;
  for (std::size_t s : entries) {
    text_width = std::max(text_width, measurer.Measure(axes.series[s].label, font).width);
  }
  const double count = static_cast<double>(entries.size());
  const double width =
      2 * theme.legend_pad + theme.legend_handle + theme.legend_handle_gap + text_width;
  const double height =
      2 * theme.legend_pad + count * row_height + (count - 1) * theme.legend_row_gap;
  const Rect area = main.plot.Inflated(-theme.legend_inset);

  LegendLayout legend;
  if (const std::optional<Placement> fixed = FixedPlacement(axes.legend)) {
    legend.box = Place(area, width, height, *fixed);
  } else {
    double best = std::numeric_limits<double>::infinity();
    const auto consider = [&](Placement candidate) {
      const Rect box = Place(area, width, height, candidate);
      const double cost = Cost(box, main, insets);
      if (cost < best) {
        best = cost;
        legend.box = box;
      }
    };
    for (const Placement& candidate : kCandidates) consider(candidate);
    for (int row = 0; row <= kFinerSteps && best > 0; ++row) {
      for (int col = 0; col <= kFinerSteps && best > 0; ++col) {
        consider({static_cast<double>(col) / kFinerSteps, static_cast<double>(row) / kFinerSteps});
      }
    }
  }

  // The line sample sits at the height of the middle of a digit, where the eye reads the label.
  const double handle_raise = measurer.Measure("0", font).ascent / 2;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double baseline =
        legend.box.top + theme.legend_pad + i * (row_height + theme.legend_row_gap) + line.ascender;
    const double x = legend.box.left + theme.legend_pad;
    legend.rows.push_back({styles[entries[i]],
                           {x, baseline - handle_raise},
                           {x + theme.legend_handle, baseline - handle_raise},
                           {axes.series[entries[i]].label,
                            font,
                            {x + theme.legend_handle + theme.legend_handle_gap, baseline},
                            HAlign::kLeft,
                            VAlign::kBaseline}});
  }
  return legend;
}

}  // namespace blocksim::renderer
