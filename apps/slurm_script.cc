#include "apps/slurm_script.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "apps/error_report.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/loader/study_parser.h"
#include "core/loader/xml_source.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

// The merge starts when every array task has ended, however it ended: a task whose runs failed
// still wrote its shard (its failures are results), and one that died leaves its shard missing
// or incomplete, which the merge reports by name. With afterok, one diverging run anywhere
// would leave the merge pending for ever.
constexpr std::string_view kMergeDependency = "--dependency=afterany:";

// Refuses what no quoting carries through sbatch: a newline ends a #SBATCH line, and a backslash
// in a log file name makes Slurm expand none of its %A and %a, so every task would write the same
// log.
void CheckForSlurm(std::string_view what, std::string_view text) {
  if (text.find_first_of("\n\r") != std::string_view::npos) {
    throw Error({}, std::string(what) + " '" + std::string(text) +
                        "' has a line break, which a Slurm batch script cannot hold");
  }
  if (text.find('\\') != std::string_view::npos) {
    throw Error({}, std::string(what) + " '" + std::string(text) +
                        "' has a backslash, which Slurm's log file names cannot hold");
  }
}

void CheckSweep(const SlurmSweep& sweep) {
  if (sweep.shards < 1) {
    throw Error({}, "a Slurm sweep needs at least 1 shard, got " + std::to_string(sweep.shards));
  }
  if (sweep.cpus < 1) {
    throw Error({},
                "a Slurm sweep needs at least 1 CPU per task, got " + std::to_string(sweep.cpus));
  }
  CheckForSlurm("the study name", sweep.study_name);
  CheckForSlurm("the path", sweep.blocksim.string());
  CheckForSlurm("the path", sweep.study.string());
  CheckForSlurm("the path", sweep.output_dir.string());
}

// A word for bash: single quotes keep everything but the single quote itself, written '\''.
std::string ShellQuote(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// A value on a #SBATCH line: sbatch reads double quotes (so spaces and '#' stay in the value) and
// takes the character after a backslash as it is.
std::string SbatchQuote(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// A log file name: `pattern` (with Slurm's %A, %a or %j) in the Slurm folder, whose own '%'
// characters are doubled so that Slurm keeps them.
std::string LogPattern(const SlurmSweep& sweep, std::string_view pattern) {
  std::string dir;
  for (const char c : SlurmDir(sweep).string()) {
    dir += c;
    if (c == '%') dir += '%';
  }
  return SbatchQuote(dir + "/" + std::string(pattern));
}

std::string ShardDir(const SlurmSweep& sweep, int k) {
  return (sweep.output_dir / sweep.study_name /
          ("shard-" + std::to_string(k) + "-of-" + std::to_string(sweep.shards)))
      .string();
}

// Runs `command` through the shell and returns what it printed on stdout; throws unless it
// exited with 0.
std::string Capture(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw Error({}, "cannot run: " + command);
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
  const int status = ::pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error({}, "failed (" +
                        (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                           : std::string("no exit status")) +
                        "): " + command);
  }
  return text;
}

// `sbatch --parsable` prints "jobid" or "jobid;cluster".
std::string SubmitOne(const std::string& command, std::ostream& out) {
  const std::string printed = Capture(command);
  const std::string id = printed.substr(0, printed.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw Error({}, "sbatch printed '" + printed + "', not a job id: " + command);
  }
  out << "submitted job " << id << ": " << command << '\n';
  return id;
}

// The executable running now, for the jobs to run the same one.
fs::path ThisExecutable() {
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) throw Error({}, "cannot find this executable's path: " + error.message());
  return exe;
}

fs::path Absolute(const std::string& path) { return fs::absolute(path).lexically_normal(); }

}  // namespace

fs::path SlurmDir(const SlurmSweep& sweep) { return sweep.output_dir / sweep.study_name / "slurm"; }

std::string SweepSbatch(const SlurmSweep& sweep) {
  CheckSweep(sweep);
  const std::string n = std::to_string(sweep.shards);
  const std::string cpus = std::to_string(sweep.cpus);
  std::ostringstream text;
  text << "#!/bin/bash\n"
       << "# blocksim sweep --slurm: study " << sweep.study_name << " in " << n
       << " shards, one per task of this job array.\n"
       << "# merge.sbatch, beside this file, merges their results once every task has succeeded.\n"
       << "#SBATCH --job-name=" << SbatchQuote(sweep.study_name) << '\n'
       << "#SBATCH --array=0-" << sweep.shards - 1 << '\n'
       << "#SBATCH --cpus-per-task=" << cpus << '\n'
       << "#SBATCH --output=" << LogPattern(sweep, "sweep-%A_%a.out") << '\n'
       << "#SBATCH --error=" << LogPattern(sweep, "sweep-%A_%a.err") << '\n'
       << "set -euo pipefail\n"
       << "exec " << ShellQuote(sweep.blocksim.string()) << " sweep "
       << ShellQuote(sweep.study.string())
       << " --shard \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}/" << n << "\""
       << " -o " << ShellQuote(sweep.output_dir.string()) << " -j " << cpus << '\n';
  return text.str();
}

std::string MergeSbatch(const SlurmSweep& sweep) {
  CheckSweep(sweep);
  std::ostringstream text;
  text << "#!/bin/bash\n"
       << "# blocksim sweep --slurm: merges the " << sweep.shards << " shards of study "
       << sweep.study_name << " (sweep.sbatch) into\n"
       << "# the results of one whole sweep; submit it with " << kMergeDependency
       << "<array job id>.\n"
       << "#SBATCH --job-name=" << SbatchQuote(sweep.study_name + "-merge") << '\n'
       << "#SBATCH --cpus-per-task=1\n"
       << "#SBATCH --output=" << LogPattern(sweep, "merge-%j.out") << '\n'
       << "#SBATCH --error=" << LogPattern(sweep, "merge-%j.err") << '\n'
       << "set -euo pipefail\n"
       << "exec " << ShellQuote(sweep.blocksim.string()) << " merge \\\n";
  for (int k = 0; k < sweep.shards; ++k) text << "  " << ShellQuote(ShardDir(sweep, k)) << " \\\n";
  text << "  -o " << ShellQuote(sweep.output_dir.string()) << '\n';
  return text.str();
}

SlurmScripts WriteSlurmScripts(const SlurmSweep& sweep) {
  const std::string sweep_text = SweepSbatch(sweep);
  const std::string merge_text = MergeSbatch(sweep);
  const fs::path dir = SlurmDir(sweep);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw Error({}, "cannot create " + dir.string() + ": " + error.message());
  const SlurmScripts scripts{dir / "sweep.sbatch", dir / "merge.sbatch"};
  WriteFileAtomically(scripts.sweep.string(), [&](std::ostream& out) { out << sweep_text; });
  WriteFileAtomically(scripts.merge.string(), [&](std::ostream& out) { out << merge_text; });
  return scripts;
}

std::string SubmitLine(const SlurmScripts& scripts) {
  return "jobid=$(sbatch --parsable " + ShellQuote(scripts.sweep.string()) + ") && sbatch " +
         std::string(kMergeDependency) + "\"${jobid%;*}\" " + ShellQuote(scripts.merge.string());
}

fs::path FindProgram(const std::string& name, const std::string& search_path) {
  std::string_view rest = search_path;
  while (true) {
    const size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string_view::npos) return {};
    rest.remove_prefix(colon + 1);
  }
}

SubmittedJobs SubmitSlurmScripts(const fs::path& sbatch, const SlurmScripts& scripts,
                                 std::ostream& out) {
  const std::string program = ShellQuote(sbatch.string()) + " --parsable ";
  SubmittedJobs jobs;
  jobs.sweep = SubmitOne(program + ShellQuote(scripts.sweep.string()), out);
  jobs.merge = SubmitOne(program + std::string(kMergeDependency) + jobs.sweep + " " +
                             ShellQuote(scripts.merge.string()),
                         out);
  return jobs;
}

int SlurmSweepCommand(const SlurmOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const StudySpec spec = ParseStudy(XmlSource::Read(options.study));
    const int runs = RunCount(spec.definition);
    const SlurmSweep sweep{.study_name = spec.definition.name,
                           .blocksim = ThisExecutable(),
                           .study = Absolute(options.study),
                           .output_dir = Absolute(options.output_dir),
                           .shards = options.shards,
                           .cpus = options.cpus};
    const SlurmScripts scripts = WriteSlurmScripts(sweep);
    out << sweep.study_name << ": " << runs << " runs in " << sweep.shards << " shards of "
        << sweep.cpus << (sweep.cpus == 1 ? " CPU" : " CPUs") << ": wrote "
        << scripts.sweep.string() << " and merge.sbatch\n";
    if (!options.submit) {
      out << "submit them with\n  " << SubmitLine(scripts) << '\n';
      return 0;
    }
    const char* path = std::getenv("PATH");
    const fs::path sbatch = FindProgram("sbatch", path ? path : "");
    if (sbatch.empty()) {
      throw Error({},
                  "--submit needs Slurm's sbatch, which is not on PATH; on a machine with "
                  "Slurm, submit the scripts with\n  " +
                      SubmitLine(scripts));
    }
    const SubmittedJobs jobs = SubmitSlurmScripts(sbatch, scripts, out);
    out << "results in " << (sweep.output_dir / sweep.study_name).string() << "/ when job "
        << jobs.merge << " has finished; logs in " << SlurmDir(sweep).string() << "/\n";
    return 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.study) << '\n';
    return 1;
  }
}

}  // namespace blocksim
