#include "renderer/figure.h"

#include <cmath>

#include "core/base/numbers.h"
#include "renderer/color.h"

namespace blocksim::renderer {
namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 16384;  // the largest viewport Mesa's software rasterizer allows
// Beyond these the layout's per-row and per-column arrays and the strokes' round caps and joins
// (about 3 triangles per pixel of width) grow without use: a 2e9-row grid took 14 GB, a line
// 1e6 px wide half a gigabyte for 100 points.
constexpr int kMaxGrid = 64;
constexpr double kMaxLineWidth = 100;

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

std::string Describe(std::size_t index, const std::string& name, const char* kind) {
  std::string text = std::string(kind) + " " + std::to_string(index);
  return name.empty() ? text : text + " (" + Quoted(name) + ")";
}

const Origin& Innermost(const Origin& inner, const Origin& outer) {
  return inner.where.empty() ? outer : inner;
}

void ValidateRange(const AxisRange& range, const char* axis, const std::string& where,
                   const Origin& origin) {
  for (const auto& limit : {range.min, range.max}) {
    if (limit && !std::isfinite(*limit)) {
      throw FigureError(origin, where + ": " + axis + " limit " + FormatNumber(*limit) +
                                    " is not a finite number");
    }
  }
  if (range.min && range.max && !(*range.min < *range.max)) {
    throw FigureError(origin, where + ": " + axis + " limits [" + FormatNumber(*range.min) + ", " +
                                  FormatNumber(*range.max) + "] are not increasing");
  }
  if (!(range.margin >= 0) || !std::isfinite(range.margin)) {
    throw FigureError(origin, where + ": " + axis + " margin must be a finite number >= 0");
  }
}

void ValidateSeries(const Series& series, const std::string& where, const Origin& origin) {
  if (series.x.size() != series.y.size()) {
    throw FigureError(origin, where + ": x has " + std::to_string(series.x.size()) +
                                  " values but y has " + std::to_string(series.y.size()));
  }
  if (!series.color.empty() && !ParseColor(series.color)) {
    throw FigureError(origin, where + ": unknown colour " + Quoted(series.color) +
                                  " (use #rrggbb or a name such as tab:blue)");
  }
  if (!(series.width > 0 && series.width <= kMaxLineWidth)) {
    throw FigureError(origin, where + ": line width " + FormatNumber(series.width) +
                                  " must be a positive number of pixels, at most " +
                                  FormatNumber(kMaxLineWidth));
  }
}

void ValidateInset(const Inset& inset, const std::string& where, const Origin& origin) {
  const bool finite = std::isfinite(inset.x0) && std::isfinite(inset.x1) &&
                      std::isfinite(inset.y0) && std::isfinite(inset.y1);
  if (!finite || !(inset.x0 < inset.x1) || !(inset.y0 < inset.y1)) {
    throw FigureError(origin, where + ": the zoomed rectangle [" + FormatNumber(inset.x0) + ", " +
                                  FormatNumber(inset.x1) + "] x [" + FormatNumber(inset.y0) + ", " +
                                  FormatNumber(inset.y1) + "] is empty");
  }
  for (double fraction : {inset.width_fraction, inset.height_fraction}) {
    if (!(fraction > 0 && fraction < 1)) {
      throw FigureError(
          origin, where + ": size fractions must lie in (0, 1), got " + FormatNumber(fraction));
    }
  }
}

void ValidateCell(const Figure& figure, std::size_t index, const std::string& where) {
  const Axes& axes = figure.axes[index];
  const Origin& origin = Innermost(axes.origin, figure.origin);
  if (axes.row < 0 || axes.col < 0 || axes.row_span < 1 || axes.col_span < 1 ||
      axes.row_span > figure.rows - axes.row || axes.col_span > figure.cols - axes.col) {
    throw FigureError(
        origin, where + " at row " + std::to_string(axes.row) + ", column " +
                    std::to_string(axes.col) + " spanning " + std::to_string(axes.row_span) + "x" +
                    std::to_string(axes.col_span) + " lies outside the " +
                    std::to_string(figure.rows) + "x" + std::to_string(figure.cols) + " grid");
  }
  for (std::size_t other = 0; other < index; ++other) {
    const Axes& b = figure.axes[other];
    const bool rows_overlap = axes.row < b.row + b.row_span && b.row < axes.row + axes.row_span;
    const bool cols_overlap = axes.col < b.col + b.col_span && b.col < axes.col + axes.col_span;
    if (rows_overlap && cols_overlap) {
      throw FigureError(origin,
                        where + " overlaps " + Describe(other, b.title, "axes") + " in the grid");
    }
  }
}

}  // namespace

void ValidateFigure(const Figure& figure) {
  const Origin& origin = figure.origin;
  if (figure.width < kMinSize || figure.height < kMinSize || figure.width > kMaxSize ||
      figure.height > kMaxSize) {
    throw FigureError(origin, "figure size " + std::to_string(figure.width) + "x" +
                                  std::to_string(figure.height) + " px is outside [" +
                                  std::to_string(kMinSize) + ", " + std::to_string(kMaxSize) + "]");
  }
  if (figure.rows < 1 || figure.cols < 1 || figure.rows > kMaxGrid || figure.cols > kMaxGrid) {
    throw FigureError(origin, "figure grid " + std::to_string(figure.rows) + "x" +
                                  std::to_string(figure.cols) +
                                  " needs at least one cell and at most " +
                                  std::to_string(kMaxGrid) + " rows and columns");
  }
  if (!(figure.font_size >= 4 && figure.font_size <= 400)) {
    throw FigureError(origin,
                      "font size " + FormatNumber(figure.font_size) + " px is outside [4, 400]");
  }
  if (figure.axes.empty()) throw FigureError(origin, "figure has no axes");
  for (std::size_t a = 0; a < figure.axes.size(); ++a) {
    const Axes& axes = figure.axes[a];
    const std::string where = Describe(a, axes.title, "axes");
    const Origin& axes_origin = Innermost(axes.origin, origin);
    ValidateCell(figure, a, where);
    ValidateRange(axes.x_range, "x", where, axes_origin);
    ValidateRange(axes.y_range, "y", where, axes_origin);
    for (std::size_t s = 0; s < axes.series.size(); ++s) {
      const Series& series = axes.series[s];
      ValidateSeries(series, where + ", " + Describe(s, series.label, "series"),
                     Innermost(series.origin, axes_origin));
    }
    for (std::size_t i = 0; i < axes.insets.size(); ++i) {
      ValidateInset(axes.insets[i], where + ", inset " + std::to_string(i), axes_origin);
    }
  }
}

std::optional<DashStyle> ParseDashStyle(std::string_view text) {
  if (text == "solid" || text == "-") return DashStyle::kSolid;
  if (text == "dashed" || text == "--") return DashStyle::kDashed;
  if (text == "dotted" || text == ":") return DashStyle::kDotted;
  if (text == "dashdot" || text == "-.") return DashStyle::kDashDot;
  return std::nullopt;
}

std::optional<LegendLocation> ParseLegendLocation(std::string_view text) {
  if (text == "none") return LegendLocation::kNone;
  if (const auto corner = ParseInsetLocation(text)) {
    switch (*corner) {
      case InsetLocation::kBest:
        return LegendLocation::kBest;
      case InsetLocation::kUpperRight:
        return LegendLocation::kUpperRight;
      case InsetLocation::kUpperLeft:
        return LegendLocation::kUpperLeft;
      case InsetLocation::kLowerLeft:
        return LegendLocation::kLowerLeft;
      case InsetLocation::kLowerRight:
        return LegendLocation::kLowerRight;
    }
  }
  return std::nullopt;
}

std::optional<InsetLocation> ParseInsetLocation(std::string_view text) {
  if (text == "best") return InsetLocation::kBest;
  if (text == "upper right") return InsetLocation::kUpperRight;
  if (text == "upper left") return InsetLocation::kUpperLeft;
  if (text == "lower left") return InsetLocation::kLowerLeft;
  if (text == "lower right") return InsetLocation::kLowerRight;
  return std::nullopt;
}

}  // namespace blocksim::renderer
