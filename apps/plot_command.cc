#include "apps/plot_command.h"

#include <exception>

#include "apps/csv_reader.h"
#include "apps/error_report.h"
#include "apps/figure_builder.h"
#include "core/base/errors.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

FigureSpec PlotSpec(const PlotOptions& options) {
  FigureAxesSpec axes;
  axes.title = options.title;
  axes.xlabel = options.xlabel.empty() ? options.x : options.xlabel;
  axes.ylabel = options.ylabel;
  axes.legend = options.y.size() > 1 ? "best" : "none";
  for (const std::string& column : options.y) {
    FigureLineSpec line;
    line.signal = column;
    line.label = column;
    line.origin = {options.csv};
    axes.lines.push_back(std::move(line));
  }
  FigureSpec spec;
  spec.file = options.output;
  spec.width = options.width;
  spec.height = options.height;
  spec.axes.push_back(std::move(axes));
  spec.origin = {options.csv};
  return spec;
}

}  // namespace

int PlotCommand(const PlotOptions& options, std::ostream& /*out*/, std::ostream& err) {
  try {
    const CsvTable table = ReadCsv(options.csv);
    const int x = table.FindColumn(options.x);
    if (x < 0) throw Error({options.csv}, "no column named '" + options.x + "' for the x axis");
    if (table.rows() == 0) throw Error({options.csv}, "the file has no data rows");
    const FigureSpec spec = PlotSpec(options);
    CheckFigureSignals({spec}, table.names);
    const renderer::Figure figure =
        BuildFigure(spec, table.columns[x],
                    [&](const std::string& name) { return table.columns[table.FindColumn(name)]; });
    renderer::RenderPng(figure, options.output);
    return 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.csv) << '\n';
    return 1;
  }
}

}  // namespace blocksim
