#include "apps/figure_builder.h"

#include <algorithm>

#include "core/base/errors.h"
#include "core/base/join_names.h"
#include "renderer/font.h"
#include "renderer/layout.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

renderer::AxisRange Range(const std::optional<std::pair<double, double>>& limits) {
  renderer::AxisRange range;
  if (limits) {
    range.min = limits->first;
    range.max = limits->second;
  }
  return range;
}

renderer::Inset BuildInset(const FigureInsetSpec& spec) {
  const std::optional<renderer::InsetLocation> location =
      renderer::ParseInsetLocation(spec.corner.empty() ? "best" : spec.corner);
  if (!location)
    throw Error(spec.origin, "the renderer cannot place an inset at '" + spec.corner + "'");
  renderer::Inset inset;
  inset.x0 = spec.xlim.first;
  inset.x1 = spec.xlim.second;
  inset.y0 = spec.ylim.first;
  inset.y1 = spec.ylim.second;
  inset.location = *location;
  return inset;
}

renderer::Series BuildSeries(const FigureLineSpec& spec, const std::vector<double>& x,
                             std::vector<double> y) {
  const std::optional<renderer::DashStyle> dash =
      renderer::ParseDashStyle(spec.dash.empty() ? "solid" : spec.dash);
  if (!dash) throw Error(spec.origin, "unknown dash style '" + spec.dash + "'");
  renderer::Series series;
  series.x = x;
  series.y = std::move(y);
  series.label = spec.label;
  series.color = spec.color;
  series.width = spec.width;
  series.dash = *dash;
  series.origin = spec.origin;
  return series;
}

renderer::Axes BuildAxes(const FigureAxesSpec& spec, const std::vector<double>& x,
                         const std::function<std::vector<double>(const std::string&)>& column) {
  const std::optional<renderer::LegendLocation> legend =
      renderer::ParseLegendLocation(spec.legend.empty() ? "best" : spec.legend);
  if (!legend)
    throw Error(spec.origin, "the renderer cannot place a legend at '" + spec.legend + "'");
  renderer::Axes axes;
  axes.row = spec.row;
  axes.col = spec.col;
  axes.row_span = spec.row_span;
  axes.col_span = spec.col_span;
  axes.title = spec.title;
  axes.x_label = spec.xlabel;
  axes.y_label = spec.ylabel;
  axes.x_range = Range(spec.xlim);
  axes.y_range = Range(spec.ylim);
  axes.legend = *legend;
  for (const FigureLineSpec& line : spec.lines) {
    axes.series.push_back(BuildSeries(line, x, column(line.signal)));
  }
  for (const FigureInsetSpec& inset : spec.insets) axes.insets.push_back(BuildInset(inset));
  axes.origin = spec.origin;
  return axes;
}

}  // namespace

void CheckFigureSignals(const std::vector<FigureSpec>& figures,
                        const std::vector<std::string>& columns) {
  for (const FigureSpec& figure : figures) {
    for (const FigureAxesSpec& axes : figure.axes) {
      for (const FigureLineSpec& line : axes.lines) {
        if (std::find(columns.begin(), columns.end(), line.signal) == columns.end()) {
          throw Error(line.origin, "no signal named '" + line.signal +
                                       "' to plot (available: " + JoinNames(columns) + ")");
        }
      }
    }
  }
}

renderer::Figure BuildFigure(const FigureSpec& spec, const std::vector<double>& x,
                             const std::function<std::vector<double>(const std::string&)>& column) {
  renderer::Figure figure;
  figure.width = spec.width;
  figure.height = spec.height;
  figure.rows = spec.rows;
  figure.cols = spec.cols;
  figure.title = spec.title;
  for (const FigureAxesSpec& axes : spec.axes) figure.axes.push_back(BuildAxes(axes, x, column));
  figure.origin = spec.origin;
  return figure;
}

void CheckFigureLayouts(const std::vector<FigureSpec>& figures, double start, double stop) {
  if (figures.empty()) return;
  const renderer::Font font(renderer::DefaultFontPath());
  for (const FigureSpec& spec : figures) {
    renderer::LayoutFigure(BuildFigure(spec, {start, stop},
                                       [](const std::string&) {
                                         return std::vector<double>{0, 1};
                                       }),
                           font);
  }
}

renderer::Figure BuildFigure(const FigureSpec& spec, const SignalLog& log) {
  return BuildFigure(spec, log.times(), [&](const std::string& name) {
    return log.Column(static_cast<size_t>(log.FindColumn(name)));
  });
}

}  // namespace blocksim
