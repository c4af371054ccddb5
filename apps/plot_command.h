#pragma once
// `blocksim plot FILE.csv --y a,b -o plot.png`: a quick figure of any numeric CSV file.

#include <ostream>
#include <string>
#include <vector>

#include "apps/csv_reader.h"
#include "core/loader/figure_spec.h"

namespace blocksim {

struct PlotOptions {
  std::string csv;
  std::string x = "time";
  std::vector<std::string> y;
  std::string output;
  std::string title;
  std::string xlabel;  // empty: the x column's name
  std::string ylabel;
  int width = 1600;
  int height = 1200;
};

// The figure `plot` draws of `table`, whose columns options.x and options.y must exist: lines
// named by their columns' labels ("y [rad/s]", CsvTable::Label), a legend, and for a single
// line its label on the y axis unless --ylabel is given.
FigureSpec PlotFigureSpec(const PlotOptions& options, const CsvTable& table);

// Writes a PNG (the only format; another extension is an error). Returns 0, or 1 when the file
// cannot be read or plotted (the message names file:line:column).
int PlotCommand(const PlotOptions& options, std::ostream& out, std::ostream& err);

}  // namespace blocksim
