#pragma once
// A <figure> element as read: plain data that the renderer's figure is built from once the
// signals are logged. Every element keeps its Origin so a figure error points back at the text.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/errors.h"

namespace blocksim {

struct FigureLineSpec {
  std::string signal;  // a logged signal's name (its `as`), or a CSV column
  std::string label;
  std::string color;   // "#1f77b4", a tab10 name ("tab:orange"), or empty for the palette
  double width = 2.0;  // pixels
  std::string dash;    // "solid", "dashed", "dotted", "dashdot"
  Origin origin;
};

// A rectangle of data drawn enlarged in a corner of its axes.
struct FigureInsetSpec {
  std::pair<double, double> xlim;
  std::pair<double, double> ylim;
  std::string corner;  // "best", "upper right", "lower right", "upper left", "lower left"
  Origin origin;
};

struct FigureAxesSpec {
  int row = 0;
  int col = 0;
  int row_span = 1;
  int col_span = 1;
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::optional<std::pair<double, double>> xlim;
  std::optional<std::pair<double, double>> ylim;
  std::string legend;  // "best" (default), "none", or a corner as for insets
  std::vector<FigureLineSpec> lines;
  std::vector<FigureInsetSpec> insets;
  Origin origin;
};

struct FigureSpec {
  std::string file;  // relative to the run's output directory
  int width = 1600;
  int height = 1200;
  int rows = 1;
  int cols = 1;
  std::string title;
  std::vector<FigureAxesSpec> axes;
  Origin origin;
};

}  // namespace blocksim
