#include "apps/plot_command.h"

#include <exception>
#include <filesystem>

#include "apps/error_report.h"
#include "apps/figure_builder.h"
#include "core/base/errors.h"
#include "core/base/join_names.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

// The renderer writes PNG alone; bytes of one format under another's name would mislead.
void CheckOutputName(const std::string& output) {
  const std::string extension = std::filesystem::path(output).extension().string();
  if (extension != ".png") {
    throw Error({output},
                "plot writes PNG images only; name the output '<name>.png'" +
                    (extension.empty() ? std::string() : " (got a '" + extension + "' name)"));
  }
}

}  // namespace

FigureSpec PlotFigureSpec(const PlotOptions& options, const CsvTable& table) {
  const std::vector<std::string>& columns = options.y;
  FigureAxesSpec axes;
  axes.title = options.title;
  axes.xlabel = options.xlabel.empty() ? table.Label(table.FindColumn(options.x)) : options.xlabel;
  axes.ylabel = options.ylabel;
  if (axes.ylabel.empty() && columns.size() == 1) {
    axes.ylabel = table.Label(table.FindColumn(columns.front()));
  }
  axes.legend = "best";
  for (const std::string& column : columns) {
    FigureLineSpec line;
    line.signal = column;
    line.label = table.Label(table.FindColumn(column));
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

int PlotCommand(const PlotOptions& options, std::ostream& /*out*/, std::ostream& err) {
  try {
    CheckOutputName(options.output);
    const CsvTable table = ReadCsv(options.csv);
    const auto check_column = [&](const std::string& column, const std::string& role) {
      if (table.FindColumn(column) >= 0) return;
      throw Error({options.csv}, "no column named '" + column + "' for " + role +
                                     " (columns: " + JoinNames(table.names) + ")");
    };
    check_column(options.x, "the x axis");
    // --y "a, b" names the columns a and b: FindColumn ignores the blanks around a name.
    for (const std::string& column : options.y) check_column(column, "--y");
    if (table.rows() == 0) throw Error({options.csv}, "the file has no data rows");
    const FigureSpec spec = PlotFigureSpec(options, table);
    const renderer::Figure figure =
        BuildFigure(spec, table.columns[table.FindColumn(options.x)],
                    [&](const std::string& name) { return table.columns[table.FindColumn(name)]; });
    renderer::RenderPng(figure, options.output);
    return 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.csv) << '\n';
    return 1;
  }
}

}  // namespace blocksim
