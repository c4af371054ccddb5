#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>

#include "apps/blocks_command.h"
#include "apps/draw_command.h"
#include "apps/plot_command.h"
#include "apps/report_command.h"
#include "apps/run_command.h"
#include "apps/validate_command.h"
#include "apps/version.h"
#include "blocks/standard_blocks.h"
#include "core/loader/seed.h"
#include "core/simulator_config.h"

namespace blocksim {
namespace {

// --set NAME=VALUE: a usage error unless there is a name before the first '='.
const CLI::Validator kAssignment(
    [](std::string& text) -> std::string {
      const size_t equals = text.find('=');
      if (equals == std::string::npos || equals == 0) {
        return "expected NAME=VALUE, got '" + text + "'";
      }
      return "";
    },
    "");

// --seed N: CLI11 alone would wrap "-3" and overflowing numbers into the unsigned range.
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      return ParseSeed(text) ? "" : "expected a whole number from 0 to 2^64-1, got '" + text + "'";
    },
    "");

struct Commands {
  RunOptions run;
  std::vector<std::string> assignments;
  double stop = 0;
  double step = 0;
  std::string solver;
  std::uint64_t seed = 0;
  ValidateOptions validate;
  BlocksOptions blocks;
  PlotOptions plot;
  DrawOptions draw;
  ReportOptions report;
};

CLI::App* AddRun(CLI::App& app, Commands& c) {
  CLI::App* run = app.add_subcommand(
      "run", "Simulate diagrams; write signals.csv, metrics.json and figures per diagram");
  run->add_option("files", c.run.files, "Diagram files (XML)")->required()->type_name("FILE");
  run->add_option("-o,--output", c.run.output_dir,
                  "Output directory; each diagram writes into DIR/<diagram name>/")
      ->type_name("DIR")
      ->capture_default_str();
  run->add_option("--set", c.assignments,
                  "Replace the diagram parameter NAME by the expression VALUE (repeatable)")
      ->type_name("NAME=VALUE")
      ->check(kAssignment)
      ->allow_extra_args(false);
  run->add_option("--solver", c.solver, "Replace the diagram's solver")
      ->type_name("SOLVER")
      ->check(CLI::IsMember(SolverNames()));
  run->add_option("--stop", c.stop, "Replace the diagram's stop time [s]")
      ->type_name("T")
      ->check(CLI::PositiveNumber);
  run->add_option("--step", c.step, "Replace the diagram's (first) step size [s]")
      ->type_name("H")
      ->check(CLI::PositiveNumber);
  run->add_option("--seed", c.seed, "Replace the diagram's random seed")
      ->type_name("N")
      ->check(kSeed);
  run->add_flag("-q,--quiet", c.run.quiet, "Print nothing but errors");
  return run;
}

CLI::App* AddValidate(CLI::App& app, Commands& c) {
  CLI::App* validate = app.add_subcommand(
      "validate", "Load and compile diagrams without running them; print FILE: ok or the errors");
  validate->add_option("files", c.validate.files, "Diagram files (XML)")
      ->required()
      ->type_name("FILE");
  return validate;
}

CLI::App* AddBlocks(CLI::App& app, Commands& c) {
  CLI::App* blocks = app.add_subcommand(
      "blocks", "List the block types, or describe one: ports, states, parameters");
  blocks->add_option("type", c.blocks.type, "A block type to describe")->type_name("TYPE");
  blocks->add_flag("--markdown", c.blocks.markdown,
                   "Print markdown (the whole reference, docs/blocks.md, without TYPE)");
  return blocks;
}

CLI::App* AddPlot(CLI::App& app, Commands& c) {
  CLI::App* plot = app.add_subcommand("plot", "Plot columns of a CSV file (e.g. signals.csv)");
  plot->add_option("csv", c.plot.csv, "CSV file: a header of names, then rows of numbers")
      ->required()
      ->type_name("FILE");
  plot->add_option("--x", c.plot.x, "Column on the x axis")
      ->type_name("NAME")
      ->capture_default_str();
  plot->add_option("--y", c.plot.y, "Columns to draw, comma separated")
      ->type_name("NAME,...")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  plot->add_option("-o,--output", c.plot.output, "PNG file to write")->type_name("PNG")->required();
  plot->add_option("--title", c.plot.title, "Figure title");
  plot->add_option("--xlabel", c.plot.xlabel, "x axis label (default: the x column)");
  plot->add_option("--ylabel", c.plot.ylabel, "y axis label");
  plot->add_option("--width", c.plot.width, "Image width [px]")
      ->capture_default_str()
      ->check(CLI::Range(16, 16384));
  plot->add_option("--height", c.plot.height, "Image height [px]")
      ->capture_default_str()
      ->check(CLI::Range(16, 16384));
  return plot;
}

CLI::App* AddDraw(CLI::App& app, Commands& c) {
  CLI::App* draw = app.add_subcommand(
      "draw", "Draw the block diagram (blocks, ports, wires, subsystems) as SVG or PNG");
  draw->add_option("file", c.draw.file, "Diagram file (XML)")->required()->type_name("FILE");
  draw->add_option("-o,--output", c.draw.output, "Image to write: .svg or .png")
      ->type_name("IMAGE")
      ->required();
  draw->add_option("--depth", c.draw.depth,
                   "Subsystem levels to open (0: every model block as one box; default: all)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  return draw;
}

CLI::App* AddReport(CLI::App& app, Commands& c) {
  CLI::App* report = app.add_subcommand(
      "report", "Write DIR/report.md: a paper's reported numbers beside the runs in DIR");
  report->add_option("values", c.report.values, "The paper's values (JSON), e.g. "
                     "diagrams/paper/paper_values.json")
      ->required()
      ->type_name("FILE");
  report->add_option("-o,--output", c.report.output_dir, "The directory `run -o` wrote")
      ->type_name("DIR")
      ->capture_default_str();
  return report;
}

// Command-line settings that were given replace the diagram's.
void CollectRunSettings(const CLI::App& run, Commands& c) {
  for (const std::string& assignment : c.assignments) {
    const size_t equals = assignment.find('=');
    c.run.load.overrides.emplace_back(assignment.substr(0, equals), assignment.substr(equals + 1));
  }
  if (run.count("--solver")) c.run.load.simulation.solver = c.solver;
  if (run.count("--stop")) c.run.load.simulation.stop = c.stop;
  if (run.count("--step")) c.run.load.simulation.step = c.step;
  if (run.count("--seed")) c.run.load.seed = c.seed;
}

}  // namespace

int RunBlocksim(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                Terminal terminal) {
  CLI::App app("blocksim: block-diagram simulation, with a library of ADRC blocks", "blocksim");
  app.set_version_flag("--version", std::string("blocksim ") + kBlocksimVersion);
  app.require_subcommand(1);
  Commands c;
  CLI::App* run = AddRun(app, c);
  CLI::App* validate = AddValidate(app, c);
  CLI::App* blocks = AddBlocks(app, c);
  CLI::App* plot = AddPlot(app, c);
  CLI::App* draw = AddDraw(app, c);
  CLI::App* report = AddReport(app, c);

  std::vector<const char*> argv = {"blocksim"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }

  // The one place the CLI reaches the standard library of blocks; commands are given it.
  const BlockRegistry& registry = StandardBlocks();
  try {
    if (run->parsed()) {
      CollectRunSettings(*run, c);
      c.run.progress = terminal.stderr_is_terminal;
      return RunCommand(c.run, registry, out, err);
    }
    if (validate->parsed()) return ValidateCommand(c.validate, registry, out, err);
    if (blocks->parsed()) return BlocksCommand(c.blocks, registry, out, err);
    if (plot->parsed()) return PlotCommand(c.plot, out, err);
    if (draw->parsed()) return DrawCommand(c.draw, registry, out, err);
    if (report->parsed()) return ReportCommand(c.report, out, err);
  } catch (const std::exception& error) {
    err << "blocksim: error: " << error.what() << '\n';
  }
  return kExitFailure;
}

}  // namespace blocksim
