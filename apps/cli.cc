#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <string_view>

#include "apps/bash_completion.h"
#include "apps/blocks_command.h"
#include "apps/draw_command.h"
#include "apps/error_report.h"
#include "apps/merge_command.h"
#include "apps/plot_command.h"
#include "apps/report_command.h"
#include "apps/run_command.h"
#include "apps/slurm_script.h"
#include "apps/sweep_command.h"
#include "apps/validate_command.h"
#include "apps/version.h"
#include "blocks/standard_blocks.h"
#include "core/base/numbers.h"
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

// --stop T, --step H, --timeout S, --max-steps N: CLI11's own range check would print the
// range's bounds as 309-digit numbers.
CLI::Validator Positive(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        const std::optional<double> value = ParseNumber(text);
        if (value && *value > 0 && std::isfinite(*value)) return "";
        return "expected a positive " + what + ", got '" + text + "'";
      },
      "");
}
const CLI::Validator kPositiveSeconds = Positive("number of seconds");
const CLI::Validator kPositiveCount = Positive("number");
const CLI::Validator kPositiveTolerance = Positive("tolerance");

struct Commands {
  RunOptions run;
  std::vector<std::string> assignments;
  double stop = 0;
  double step = 0;
  double rtol = 0;
  double atol = 0;
  double timeout = 0;
  std::string solver;
  std::uint64_t seed = 0;
  ValidateOptions validate;
  BlocksOptions blocks;
  PlotOptions plot;
  DrawOptions draw;
  ReportOptions report;
  SweepOptions sweep;
  std::string shard;
  MergeOptions merge;
  SlurmOptions slurm;
  std::string shell;
};

// -o DIR, the folder a command writes its results into; `what` says where in it.
void AddOutputDir(CLI::App& command, std::string& dir, const std::string& what) {
  command.add_option("-o,--output", dir, "Output directory; " + what)
      ->type_name("DIR")
      ->capture_default_str();
}

// The size limits of a run (core/run_limits.h), on every command that loads diagrams to run.
void AddRunLimits(CLI::App& command, RunLimits& limits) {
  command.add_option("--max-steps", limits.max_steps, "Refuse runs of more fixed steps")
      ->type_name("N")
      ->capture_default_str()
      ->check(kPositiveCount);
  command
      .add_option("--max-log-rows", limits.max_log_rows,
                  "Refuse runs that log more rows per signal")
      ->type_name("N")
      ->capture_default_str()
      ->check(kPositiveCount);
}

CLI::App* AddRun(CLI::App& app, Commands& c) {
  CLI::App* run = app.add_subcommand(
      "run", "Simulate diagrams; write signals.csv, metrics.json and figures per diagram");
  CLI::Option* files =
      run->add_option("files", c.run.files, "Diagram files (XML; - reads the standard input)")
          ->type_name("FILE");
  CLI::Option* study =
      run->add_option(
             "--study", c.run.study,
             "Instead of FILE: run one run of this study (with --index), as a sweep runs it")
          ->type_name("STUDY")
          ->excludes(files);
  run->add_option("--index", c.run.study_index, "The run of --study to run, from 0")
      ->type_name("K")
      ->check(CLI::NonNegativeNumber)
      ->needs(study);
  study->needs("--index");
  run->final_callback([&c] {
    if (c.run.files.empty() && c.run.study.empty()) {
      throw CLI::RequiredError("FILE (or --study with --index)");
    }
  });
  AddOutputDir(*run, c.run.output_dir, "each diagram writes into DIR/<diagram name>/");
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
      ->check(kPositiveSeconds);
  run->add_option("--step", c.step, "Replace the diagram's (first) step size [s]")
      ->type_name("H")
      ->check(kPositiveSeconds);
  run->add_option("--rtol", c.rtol, "Replace the diagram's relative tolerance (adaptive solvers)")
      ->type_name("R")
      ->check(kPositiveTolerance);
  run->add_option("--atol", c.atol, "Replace the diagram's absolute tolerance (adaptive solvers)")
      ->type_name("A")
      ->check(kPositiveTolerance);
  run->add_option("--seed", c.seed,
                  "Replace the run seed, which seeds the random blocks the diagram leaves unseeded")
      ->type_name("N")
      ->check(kSeed);
  run->add_flag("--no-figures", c.run.no_figures,
                "Draw no figures (the graphics libraries are then never loaded)");
  run->add_option("--timeout", c.timeout,
                  "Stop a diagram's run after S seconds of wall time, keeping what it computed "
                  "(status \"timeout\" in metrics.json, exit code 124)")
      ->type_name("S")
      ->check(kPositiveSeconds);
  run->add_flag("--csv-units", c.run.csv_units,
                "Write units into signals.csv's header: \"time [s]\", \"y [rad/s]\"");
  run->add_flag("--step-profile", c.run.step_profile,
                "Record where the solver's steps went: \"step_profile\" in metrics.json and "
                "step_profile.png (step size against time)");
  run->add_flag("-q,--quiet", c.run.quiet, "Print nothing but errors");
  AddRunLimits(*run, c.run.load.limits);
  return run;
}

// --shard k/N with 0 <= k < N.
std::optional<ShardChoice> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  ShardChoice shard;
  const auto read = [](std::string_view digits, int& value) {
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return result.ec == std::errc{} && result.ptr == digits.data() + digits.size();
  };
  const std::string_view whole = text;
  if (!read(whole.substr(0, slash), shard.shard) || !read(whole.substr(slash + 1), shard.shards) ||
      shard.shard < 0 || shard.shard >= shard.shards) {
    return std::nullopt;
  }
  return shard;
}

const CLI::Validator kShard(
    [](std::string& text) -> std::string {
      return ParseShard(text) ? "" : "expected k/N with 0 <= k < N, got '" + text + "'";
    },
    "");

CLI::App* AddSweep(CLI::App& app, Commands& c) {
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a study's runs on all cores; write runs.csv, summary.json and kept signals");
  sweep->add_option("study", c.sweep.study, "Study file (XML, docs/study-format.md)")
      ->required()
      ->type_name("STUDY");
  sweep->add_option("-j,--jobs", c.sweep.threads, "Runs at once (default: one per core)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  AddOutputDir(*sweep, c.sweep.output_dir, "the study writes into DIR/<study name>/");
  sweep
      ->add_option("--shard", c.shard,
                   "Run only shard k of N (from 0) into DIR/<study name>/shard-k-of-N/, for merge")
      ->type_name("k/N")
      ->check(kShard);
  sweep->add_flag("-q,--quiet", c.sweep.quiet, "Print nothing but errors");
  AddRunLimits(*sweep, c.sweep.limits);
  return sweep;
}

// sweep --slurm N [--submit]: instead of running, the batch scripts of a Slurm job array.
void AddSlurm(CLI::App& sweep, Commands& c) {
  CLI::Option* slurm =
      sweep
          .add_option("--slurm", c.slurm.shards,
                      "Instead of running: write DIR/<study name>/slurm/sweep.sbatch, a Slurm job "
                      "array of N shards, and merge.sbatch, which merges them (docs/cluster.md)")
          ->type_name("N")
          ->check(CLI::PositiveNumber)
          ->excludes("--shard");
  sweep.add_flag("--submit", c.slurm.submit, "Submit both with sbatch, the merge after the array")
      ->needs(slurm);
}

CLI::App* AddMerge(CLI::App& app, Commands& c) {
  CLI::App* merge = app.add_subcommand(
      "merge", "Join the shard folders of sweep --shard into the files of one whole sweep");
  merge->add_option("shards", c.merge.shard_dirs, "Shard folders (DIR/<study>/shard-k-of-N)")
      ->required()
      ->type_name("SHARD_DIR");
  AddOutputDir(*merge, c.merge.output_dir, "the merge writes into DIR/<study name>/");
  merge->add_flag("-q,--quiet", c.merge.quiet, "Print nothing but errors");
  return merge;
}

CLI::App* AddValidate(CLI::App& app, Commands& c) {
  CLI::App* validate = app.add_subcommand(
      "validate", "Load and compile diagrams without running them; print FILE: ok or the errors");
  validate->add_option("files", c.validate.files, "Diagram files (XML; - reads the standard input)")
      ->required()
      ->type_name("FILE");
  AddRunLimits(*validate, c.validate.limits);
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
  draw->add_option("file", c.draw.file, "Diagram file (XML; - reads the standard input)")
      ->required()
      ->type_name("FILE");
  draw->add_option("-o,--output", c.draw.output, "Image to write: .svg or .png")
      ->type_name("IMAGE")
      ->required();
  draw->add_option("--depth", c.draw.depth,
                   "Subsystem levels to open (0: every model block as one box; default: all)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  return draw;
}

CLI::App* AddCompletion(CLI::App& app, Commands& c) {
  CLI::App* completion = app.add_subcommand(
      "completion", "Print a shell completion script: source <(blocksim completion bash)");
  completion->add_option("shell", c.shell, "The shell")->required()->check(CLI::IsMember({"bash"}));
  return completion;
}

CLI::App* AddReport(CLI::App& app, Commands& c) {
  CLI::App* report = app.add_subcommand(
      "report", "Write DIR/report.md: a paper's reported numbers beside the runs in DIR");
  report
      ->add_option("values", c.report.values,
                   "The paper's values (JSON), e.g. "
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
  if (run.count("--rtol")) c.run.load.simulation.rtol = c.rtol;
  if (run.count("--atol")) c.run.load.simulation.atol = c.atol;
  if (run.count("--seed")) c.run.load.seed = c.seed;
  if (run.count("--timeout")) c.run.timeout_seconds = c.timeout;
}

// CLI11 reports a mistyped command as "A subcommand is required".
std::optional<std::string> UnknownCommand(const CLI::App& app,
                                          const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') return std::nullopt;
  std::string names;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == args[0]) return std::nullopt;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  return "blocksim: error: unknown command '" + PrintableText(args[0]) + "' (commands: " + names +
         "; blocksim --help describes them)";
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
  CLI::App* sweep = AddSweep(app, c);
  AddSlurm(*sweep, c);
  CLI::App* merge = AddMerge(app, c);
  CLI::App* completion = AddCompletion(app, c);
  for (CLI::App* command : app.get_subcommands({})) {
    command->set_version_flag("--version", std::string("blocksim ") + kBlocksimVersion);
  }

  if (const auto unknown = UnknownCommand(app, args)) {
    err << *unknown << '\n';
    return kExitUsage;
  }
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
    if (sweep->parsed() && c.slurm.shards > 0) {
      c.slurm.study = c.sweep.study;
      c.slurm.output_dir = c.sweep.output_dir;
      if (c.sweep.threads > 0) c.slurm.cpus = c.sweep.threads;
      return SlurmSweepCommand(c.slurm, out, err);
    }
    if (sweep->parsed()) {
      if (!c.shard.empty()) c.sweep.shard = ParseShard(c.shard);
      c.sweep.progress = terminal.stderr_is_terminal;
      return SweepCommand(c.sweep, registry, out, err);
    }
    if (merge->parsed()) return MergeCommand(c.merge, out, err);
    if (completion->parsed()) {
      out << BashCompletion(app, SolverNames());
      return kExitOk;
    }
  } catch (const std::exception& error) {
    err << "blocksim: error: " << PrintableText(error.what()) << '\n';
  }
  return kExitFailure;
}

}  // namespace blocksim
