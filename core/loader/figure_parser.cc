#include "core/loader/figure_parser.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "core/base/join_names.h"
#include "core/base/numbers.h"
#include "core/loader/element_rules.h"
#include "core/loader/output_names.h"

namespace blocksim {
namespace {

// The renderer's placements: a named corner, or "best" (where it covers the least data).
constexpr std::array<std::string_view, 5> kCorners = {"best", "upper right", "lower right",
                                                      "upper left", "lower left"};
constexpr std::array<std::string_view, 4> kDashes = {"solid", "dashed", "dotted", "dashdot"};
constexpr std::array<std::string_view, 10> kTabColors = {
    "blue", "orange", "green", "red", "purple", "brown", "pink", "gray", "olive", "cyan"};

template <size_t N>
bool Contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

template <size_t N>
std::string Join(const std::array<std::string_view, N>& names) {
  return JoinNames(names, [](std::string_view name) { return "'" + std::string(name) + "'"; });
}

// `fallback` when the attribute is absent.
std::string OneOf(const XmlElement& element, std::string_view attribute, std::string fallback,
                  bool (*valid)(std::string_view), const std::string& expected) {
  const std::string* value = element.Find(attribute);
  if (!value) return fallback;
  if (!valid(*value)) {
    throw Error(element.origin, DescribeAttribute(element, attribute) + " must be " + expected +
                                    ", got '" + *value + "'");
  }
  return *value;
}

bool IsCorner(std::string_view name) { return Contains(kCorners, name); }
bool IsLegend(std::string_view name) { return name == "none" || IsCorner(name); }
bool IsDash(std::string_view name) { return Contains(kDashes, name); }
bool IsColor(std::string_view name) {
  if (name.size() == 7 && name[0] == '#') {
    return std::all_of(name.begin() + 1, name.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
  }
  return name.starts_with("tab:") && Contains(kTabColors, name.substr(4));
}

std::string Text(const XmlElement& element, std::string_view attribute) {
  const std::string* value = element.Find(attribute);
  return value ? *value : std::string();
}

int Integer(const XmlElement& element, std::string_view attribute, int fallback, int minimum) {
  const std::string* value = element.Find(attribute);
  return value ? PlainInteger(element, attribute, *value, minimum) : fallback;
}

// The renderer's limits (renderer/figure.cc), checked here too so that a figure it would
// refuse is reported before the run rather than after it.
constexpr int kMinSize = 16;
constexpr int kMaxSize = 16384;
constexpr int kMaxGrid = 64;
constexpr double kMaxLineWidth = 100;

int IntegerUpTo(const XmlElement& element, std::string_view attribute, int fallback, int minimum,
                int maximum) {
  const int value = Integer(element, attribute, fallback, minimum);
  if (value > maximum) {
    throw Error(element.origin, DescribeAttribute(element, attribute) + " must be at most " +
                                    std::to_string(maximum) + ", got " + std::to_string(value));
  }
  return value;
}

FigureLineSpec ParseLine(const XmlElement& element) {
  CheckAttributes(element, {"signal", "label", "color", "width", "dash"});
  CheckChildren(element, {});
  FigureLineSpec line;
  line.signal = RequiredAttribute(element, "signal");
  line.label = element.Find("label") ? *element.Find("label") : line.signal;
  line.color = OneOf(element, "color", "", IsColor,
                     "'#rrggbb' or one of 'tab:" + std::string(kTabColors[0]) +
                         "' ... 'tab:" + std::string(kTabColors.back()) + "'");
  if (const std::string* width = element.Find("width")) {
    line.width = PlainNumber(element, "width", *width);
    if (line.width <= 0 || line.width > kMaxLineWidth) {
      throw Error(element.origin,
                  DescribeAttribute(element, "width") + " must be positive and at most " +
                      FormatNumber(kMaxLineWidth) + " (pixels), got '" + *width + "'");
    }
  }
  line.dash = OneOf(element, "dash", "solid", IsDash, "one of " + Join(kDashes));
  line.origin = element.origin;
  return line;
}

FigureInsetSpec ParseInset(const XmlElement& element) {
  CheckAttributes(element, {"xlim", "ylim", "corner"});
  CheckChildren(element, {});
  FigureInsetSpec inset;
  inset.xlim = PlainRange(element, "xlim", RequiredAttribute(element, "xlim"));
  inset.ylim = PlainRange(element, "ylim", RequiredAttribute(element, "ylim"));
  inset.corner = OneOf(element, "corner", "upper right", IsCorner, "one of " + Join(kCorners));
  inset.origin = element.origin;
  return inset;
}

FigureAxesSpec ParseAxes(const XmlElement& element, const FigureSpec& figure) {
  CheckAttributes(element, {"row", "col", "row-span", "col-span", "title", "xlabel", "ylabel",
                            "xlim", "ylim", "legend"});
  CheckChildren(element, {{"line"}, {"inset"}}, /*ordered=*/false);
  FigureAxesSpec axes;
  axes.row = Integer(element, "row", 0, 0);
  axes.col = Integer(element, "col", 0, 0);
  axes.row_span = Integer(element, "row-span", 1, 1);
  axes.col_span = Integer(element, "col-span", 1, 1);
  if (axes.row_span > figure.rows - axes.row || axes.col_span > figure.cols - axes.col) {
    throw Error(element.origin, "<axes> at row " + std::to_string(axes.row) + ", col " +
                                    std::to_string(axes.col) + " does not fit the figure's " +
                                    std::to_string(figure.rows) + "x" +
                                    std::to_string(figure.cols) + " grid");
  }
  for (const FigureAxesSpec& other : figure.axes) {
    const bool rows_overlap =
        axes.row < other.row + other.row_span && other.row < axes.row + axes.row_span;
    const bool cols_overlap =
        axes.col < other.col + other.col_span && other.col < axes.col + axes.col_span;
    if (rows_overlap && cols_overlap) {
      throw Error(element.origin,
                  "<axes> overlaps the <axes> at " + other.origin.where + " in the figure grid");
    }
  }
  axes.title = Text(element, "title");
  axes.xlabel = Text(element, "xlabel");
  axes.ylabel = Text(element, "ylabel");
  if (const std::string* xlim = element.Find("xlim"))
    axes.xlim = PlainRange(element, "xlim", *xlim);
  if (const std::string* ylim = element.Find("ylim"))
    axes.ylim = PlainRange(element, "ylim", *ylim);
  axes.legend = OneOf(element, "legend", "best", IsLegend, "'none' or one of " + Join(kCorners));
  for (const XmlElement& child : element.children) {
    if (child.name == "line") {
      axes.lines.push_back(ParseLine(child));
    } else {
      axes.insets.push_back(ParseInset(child));
    }
  }
  axes.origin = element.origin;
  return axes;
}

}  // namespace

FigureSpec ParseFigure(const XmlElement& element) {
  CheckAttributes(element, {"file", "width", "height", "rows", "cols", "title"});
  CheckChildren(element, {{"axes", true}});
  FigureSpec figure;
  figure.file = RequiredAttribute(element, "file");
  ThrowIfProblem(element, "file", figure.file, RelativePathProblem(figure.file));
  if (!figure.file.ends_with(".png") || figure.file.size() == 4) {
    throw Error(element.origin, DescribeAttribute(element, "file") +
                                    " must name a .png file, got '" + figure.file + "'");
  }
  figure.width = IntegerUpTo(element, "width", figure.width, kMinSize, kMaxSize);
  figure.height = IntegerUpTo(element, "height", figure.height, kMinSize, kMaxSize);
  figure.rows = IntegerUpTo(element, "rows", figure.rows, 1, kMaxGrid);
  figure.cols = IntegerUpTo(element, "cols", figure.cols, 1, kMaxGrid);
  figure.title = Text(element, "title");
  figure.origin = element.origin;
  if (element.children.empty()) {
    throw Error(element.origin, "<figure> needs at least one <axes>");
  }
  for (const XmlElement& child : element.children) figure.axes.push_back(ParseAxes(child, figure));
  return figure;
}

}  // namespace blocksim
