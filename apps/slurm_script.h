#pragma once
// `blocksim sweep STUDY --slurm N [--submit]`: a study's N shards as one Slurm job array, and the
// merge of their results as a job that starts when the whole array has succeeded. blocksim writes
// the batch scripts and, asked to, submits them with sbatch; Slurm does all the scheduling.
//
// DIR/<study name>/slurm/ gets
//   sweep.sbatch  array task k of 0..N-1 runs `blocksim sweep STUDY --shard k/N -o DIR -j CPUS`,
//                 which writes DIR/<study name>/shard-k-of-N/
//   merge.sbatch  `blocksim merge` of the N shard folders into DIR/<study name>/, the files an
//                 unsharded sweep writes
// and the jobs' logs (sweep-<array job>_<task>.out/.err, merge-<job>.out/.err). Every path in
// the scripts is absolute, so they run from any folder, on any node that sees the same files.

#include <filesystem>
#include <ostream>
#include <string>

namespace blocksim {

struct SlurmSweep {
  std::string study_name;            // the job name; results go to DIR/<study name>/
  std::filesystem::path blocksim;    // the executable the jobs run, absolute
  std::filesystem::path study;       // the study file, absolute
  std::filesystem::path output_dir;  // DIR, absolute
  int shards = 1;                    // N, the array's size
  int cpus = 1;                      // per array task: --cpus-per-task and sweep -j
};

// DIR/<study name>/slurm
std::filesystem::path SlurmDir(const SlurmSweep& sweep);

// The scripts' text. Throw blocksim::Error for a path or name Slurm cannot take (a newline, or a
// backslash, which turns off the %A and %a of the log names), a shard count below 1 or a CPU
// count below 1.
std::string SweepSbatch(const SlurmSweep& sweep);
std::string MergeSbatch(const SlurmSweep& sweep);

struct SlurmScripts {
  std::filesystem::path sweep;  // SlurmDir/sweep.sbatch
  std::filesystem::path merge;  // SlurmDir/merge.sbatch
};

// Creates SlurmDir and writes both scripts there (replacing earlier ones).
SlurmScripts WriteSlurmScripts(const SlurmSweep& sweep);

// One shell line that submits both scripts by hand, the merge after the array:
//   jobid=$(sbatch --parsable 'sweep.sbatch') && sbatch --dependency=afterany:"${jobid%;*}"
//   'merge.sbatch'
std::string SubmitLine(const SlurmScripts& scripts);

// The program `name` in the folders of `search_path` (PATH's form, ':'-separated; an empty entry
// is the current folder), or an empty path if none has it as an executable file.
std::filesystem::path FindProgram(const std::string& name, const std::string& search_path);

struct SubmittedJobs {
  std::string sweep;  // the array's job id
  std::string merge;  // the merge job's id
};

// Submits the array with `sbatch --parsable`, then the merge with --dependency=afterany on the
// array, printing each command and the job id it gave to `out`. Throws blocksim::Error when
// sbatch fails (its own message goes to this process's stderr) or prints no job id.
SubmittedJobs SubmitSlurmScripts(const std::filesystem::path& sbatch, const SlurmScripts& scripts,
                                 std::ostream& out);

// What `sweep --slurm` is given on the command line.
struct SlurmOptions {
  std::string study;       // as given
  std::string output_dir;  // -o, as given
  int shards = 0;          // --slurm N
  int cpus = 1;            // -j, or 1
  bool submit = false;     // --submit
};

// `blocksim sweep STUDY --slurm N [--submit]`: reads the study (for its name and run count),
// writes the scripts for this executable and prints where they are to `out`, then either prints
// SubmitLine or submits them with the sbatch found on PATH. Returns 0, or 1 after printing the
// error (a bad study, no sbatch on PATH, a failed submission) to `err`.
int SlurmSweepCommand(const SlurmOptions& options, std::ostream& out, std::ostream& err);

}  // namespace blocksim
