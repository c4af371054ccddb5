#pragma once
// The figure model: plain data that says what a figure shows, with no drawing in it. A figure is
// a W x H pixel image holding a grid of axes; each axes holds line series, its labels, limits,
// a legend and inset zoom boxes. The diagram loader builds one from a <figure> element, C++ code
// builds one directly:
//
//   Figure figure{.width = 800, .height = 600};
//   Axes& axes = figure.axes.emplace_back();
//   axes.series.push_back({.x = t, .y = speed, .label = "NLESO"});

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/errors.h"

namespace blocksim::renderer {

enum class DashStyle { kSolid, kDashed, kDotted, kDashDot };

// "best" puts the legend where it covers the fewest drawn data points.
enum class LegendLocation { kBest, kUpperRight, kUpperLeft, kLowerLeft, kLowerRight, kNone };

// "best" picks the corner that covers the least data and stays clear of the zoomed rectangle.
enum class InsetLocation { kBest, kUpperRight, kUpperLeft, kLowerLeft, kLowerRight };

struct Series {
  std::vector<double> x{};
  std::vector<double> y{};  // non-finite values leave a gap in the line
  std::string label{};      // the legend entry; an empty label keeps the series out of the legend
  std::string color{};      // "#rrggbb", "tab:blue", ...; empty takes the next tab10 colour
  double width = 2.0;       // line width in pixels
  DashStyle dash = DashStyle::kSolid;
  Origin origin{};  // where the series was declared, for error messages
};

// The limits of one axis. A side without a fixed value follows the data, widened by `margin`
// times the data span on each free side.
struct AxisRange {
  std::optional<double> min{};
  std::optional<double> max{};
  double margin = 0.05;
};

// A close-up: the data rectangle [x0, x1] x [y0, y1] drawn enlarged in a corner of the axes,
// with that rectangle outlined in the main plot and joined to the close-up by two thin lines.
struct Inset {
  double x0 = 0;
  double x1 = 1;
  double y0 = 0;
  double y1 = 1;
  InsetLocation location = InsetLocation::kBest;
  double width_fraction = 0.4;   // of the axes' plot width
  double height_fraction = 0.4;  // of the axes' plot height
};

struct Axes {
  int row = 0;  // grid cell of the top-left corner
  int col = 0;
  int row_span = 1;
  int col_span = 1;
  std::string title{};
  std::string x_label{};
  std::string y_label{};  // drawn rotated by 90 degrees
  AxisRange x_range{};
  AxisRange y_range{};
  bool grid = true;
  LegendLocation legend = LegendLocation::kBest;
  std::vector<Series> series{};
  std::vector<Inset> insets{};
  Origin origin{};
};

struct Figure {
  int width = 1600;  // pixels
  int height = 1200;
  int rows = 1;
  int cols = 1;
  std::string title{};
  double font_size = 16;  // pixels, for tick and axis labels; titles are drawn larger
  std::vector<Axes> axes{};
  Origin origin{};
};

// A figure that cannot be drawn as given; the message names the axes and series.
class FigureError : public Error {
 public:
  using Error::Error;
};

// Throws FigureError for: no axes, a size outside [16, 16384] px, a grid of more than 64 rows or
// columns, an axes outside the grid or on top of another, x and y of different lengths, an
// unknown colour, a line width outside (0, 100] px, fixed limits that are not finite or not
// increasing, and insets with an empty rectangle.
void ValidateFigure(const Figure& figure);

// The names the figure XML uses: "solid" "dashed" "dotted" "dashdot" (or "-" "--" ":" "-."),
// "best" "upper right" "upper left" "lower left" "lower right" and, for legends, "none".
std::optional<DashStyle> ParseDashStyle(std::string_view text);
std::optional<LegendLocation> ParseLegendLocation(std::string_view text);
std::optional<InsetLocation> ParseInsetLocation(std::string_view text);

}  // namespace blocksim::renderer
