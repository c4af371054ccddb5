// `blocksim sweep --slurm`: the batch scripts as text and as bash runs them, their submission
// through a stand-in sbatch, and the command line around them. The real Slurm run is
// scripts/test-cluster.sh.

#include "apps/slurm_script.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "apps/sweep_outputs.h"
#include "core/base/errors.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

SlurmSweep Plain() {
  return {.study_name = "omega0_sweep",
          .blocksim = "/opt/blocksim/bin/blocksim",
          .study = "/home/me/studies/omega0_sweep.xml",
          .output_dir = "/scratch/me/out",
          .shards = 3,
          .cpus = 4};
}

// Writes an executable shell script.
std::string WriteProgram(const test_support::ScratchDir& dir, const std::string& name,
                         const std::string& text) {
  const std::string path = dir.Write(name, "#!/bin/sh\n" + text);
  ::chmod(path.c_str(), 0755);
  return path;
}

// Runs `command` with /bin/sh; returns its exit status and what it printed on stdout.
std::pair<int, std::string> Shell(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

// `path` in single quotes, each of its own written '\''.
std::string Quoted(const std::string& path) {
  std::string quoted = "'";
  for (const char c : path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The lines of `text`.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SlurmScriptTest, TheSweepIsAJobArrayWithOneShardPerTask) {
  EXPECT_EQ(
      SweepSbatch(Plain()),
      "#!/bin/bash\n"
      "# blocksim sweep --slurm: study omega0_sweep in 3 shards, one per task of this job array.\n"
      "# merge.sbatch, beside this file, merges their results once every task has succeeded.\n"
      "#SBATCH --job-name=\"omega0_sweep\"\n"
      "#SBATCH --array=0-2\n"
      "#SBATCH --cpus-per-task=4\n"
      "#SBATCH --output=\"/scratch/me/out/omega0_sweep/slurm/sweep-%A_%a.out\"\n"
      "#SBATCH --error=\"/scratch/me/out/omega0_sweep/slurm/sweep-%A_%a.err\"\n"
      "set -euo pipefail\n"
      "exec '/opt/blocksim/bin/blocksim' sweep '/home/me/studies/omega0_sweep.xml'"
      " --shard \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}/3\""
      " -o '/scratch/me/out' -j 4\n");
}

TEST(SlurmScriptTest, TheMergeJoinsEveryShardFolder) {
  EXPECT_EQ(
      MergeSbatch(Plain()),
      "#!/bin/bash\n"
      "# blocksim sweep --slurm: merges the 3 shards of study omega0_sweep (sweep.sbatch) into\n"
      "# the results of one whole sweep; submit it with --dependency=afterany:<array job id>.\n"
      "#SBATCH --job-name=\"omega0_sweep-merge\"\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output=\"/scratch/me/out/omega0_sweep/slurm/merge-%j.out\"\n"
      "#SBATCH --error=\"/scratch/me/out/omega0_sweep/slurm/merge-%j.err\"\n"
      "set -euo pipefail\n"
      "exec '/opt/blocksim/bin/blocksim' merge \\\n"
      "  '/scratch/me/out/omega0_sweep/shard-0-of-3' \\\n"
      "  '/scratch/me/out/omega0_sweep/shard-1-of-3' \\\n"
      "  '/scratch/me/out/omega0_sweep/shard-2-of-3' \\\n"
      "  -o '/scratch/me/out'\n");
}

TEST(SlurmScriptTest, TheMergeNamesTheFoldersTheShardsWrite) {
  SlurmSweep sweep = Plain();
  sweep.shards = 7;
  const std::string merge = MergeSbatch(sweep);
  StudyDefinition study;
  study.name = sweep.study_name;
  for (int k = 0; k < sweep.shards; ++k) {
    const fs::path dir = ShardOutputDir(sweep.output_dir.string(), study, k, sweep.shards);
    EXPECT_NE(merge.find("  " + Quoted(dir.string()) + " \\\n"), std::string::npos) << k;
  }
  EXPECT_NE(SweepSbatch(sweep).find("#SBATCH --array=0-6\n"), std::string::npos);
}

TEST(SlurmScriptTest, ASingleShardIsAnArrayOfOne) {
  SlurmSweep sweep = Plain();
  sweep.shards = 1;
  sweep.cpus = 1;
  const std::string script = SweepSbatch(sweep);
  EXPECT_NE(script.find("#SBATCH --array=0-0\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=1\n"), std::string::npos);
  EXPECT_NE(script.find("/1\" -o '/scratch/me/out' -j 1\n"), std::string::npos);
}

// Paths with spaces, quotes of both kinds, '$', '#' and '%' reach blocksim as they are, and the
// #SBATCH lines quote them as sbatch reads them (double quotes, \" for a quote, %% for a %).
class SlurmPathsTest : public ::testing::Test {
 protected:
  SlurmPathsTest() {
    const std::string awkward = dir_.path() + "/it's a \"odd\" $HOME #1 50%";
    sweep_ = {.study_name = "my study",
              .blocksim = WriteProgram(dir_, "it's a \"odd\" $HOME #1 50%/block sim",
                                       "for a in \"$@\"; do printf '%s\\n' \"$a\"; done\n"),
              .study = awkward + "/the study.xml",
              .output_dir = awkward + "/out put",
              .shards = 3,
              .cpus = 2};
    scripts_ = WriteSlurmScripts(sweep_);
  }
  test_support::ScratchDir dir_;
  SlurmSweep sweep_;
  SlurmScripts scripts_;
};

TEST_F(SlurmPathsTest, TheSweepTaskGetsItsShardAndThePathsAsTheyAre) {
  const auto [code, printed] =
      Shell("SLURM_ARRAY_TASK_ID=2 bash " + Quoted(scripts_.sweep.string()));
  EXPECT_EQ(code, 0);
  EXPECT_EQ(Lines(printed),
            (std::vector<std::string>{"sweep", sweep_.study.string(), "--shard", "2/3", "-o",
                                      sweep_.output_dir.string(), "-j", "2"}));
}

TEST_F(SlurmPathsTest, TheMergeGetsEveryShardFolderAsItIs) {
  const auto [code, printed] = Shell("bash " + Quoted(scripts_.merge.string()));
  EXPECT_EQ(code, 0);
  const std::string shards = sweep_.output_dir.string() + "/my study/shard-";
  EXPECT_EQ(Lines(printed),
            (std::vector<std::string>{"merge", shards + "0-of-3", shards + "1-of-3",
                                      shards + "2-of-3", "-o", sweep_.output_dir.string()}));
}

TEST_F(SlurmPathsTest, TheDirectivesQuoteForSbatch) {
  const std::string logs =
      dir_.path() + "/it's a \\\"odd\\\" $HOME #1 50%%/out put/my study/slurm/sweep-%A_%a";
  const std::string script = test_support::ReadFile(scripts_.sweep.string());
  EXPECT_NE(script.find("#SBATCH --job-name=\"my study\"\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=\"" + logs + ".out\"\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --error=\"" + logs + ".err\"\n"), std::string::npos);
  EXPECT_EQ(scripts_.sweep, sweep_.output_dir / "my study" / "slurm" / "sweep.sbatch");
  EXPECT_EQ(scripts_.merge, sweep_.output_dir / "my study" / "slurm" / "merge.sbatch");
}

TEST_F(SlurmPathsTest, OutsideSlurmTheSweepScriptRefusesToRun) {
  const auto [code, printed] =
      Shell("env -u SLURM_ARRAY_TASK_ID bash " + Quoted(scripts_.sweep.string()) + " 2>&1");
  EXPECT_NE(code, 0);
  EXPECT_NE(printed.find("submit this script with sbatch"), std::string::npos) << printed;
}

TEST(SlurmScriptTest, RefusesWhatSlurmCannotTake) {
  const auto refused = [](const SlurmSweep& sweep, const std::string& message) {
    try {
      SweepSbatch(sweep);
      ADD_FAILURE() << "no error, expected: " << message;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
  };
  SlurmSweep sweep = Plain();
  sweep.output_dir = "/scratch/line\nbreak";
  refused(sweep, "has a line break");
  sweep = Plain();
  sweep.study = "/home/me/back\\slash.xml";
  refused(sweep, "has a backslash");
  sweep = Plain();
  sweep.study_name = "two\nlines";
  refused(sweep, "the study name 'two\nlines' has a line break");
  sweep = Plain();
  sweep.shards = 0;
  refused(sweep, "at least 1 shard, got 0");
  sweep = Plain();
  sweep.cpus = 0;
  refused(sweep, "at least 1 CPU per task, got 0");
}

TEST(SlurmScriptTest, FindProgramTakesTheFirstExecutableOnThePath) {
  test_support::ScratchDir dir;
  dir.Write("a/sbatch", "not executable");
  const std::string b = WriteProgram(dir, "b/sbatch", "");
  WriteProgram(dir, "c/sbatch", "");
  const std::string a_b_c = dir.path() + "/a:" + dir.path() + "/b:" + dir.path() + "/c";
  EXPECT_EQ(FindProgram("sbatch", a_b_c), fs::path(b));
  EXPECT_EQ(FindProgram("sbatch", dir.path() + "/a"), fs::path());
  EXPECT_EQ(FindProgram("srun", a_b_c), fs::path());
  EXPECT_EQ(FindProgram("sbatch", ""), fs::path());
}

// A stand-in for sbatch: logs its arguments to sbatch.log beside itself and prints the next
// line of sbatch.ids (removing it), as `sbatch --parsable` prints a job id.
class FakeSbatchTest : public ::testing::Test {
 protected:
  FakeSbatchTest() {
    sbatch_ = WriteProgram(dir_, "bin/sbatch",
                           "here=$(dirname \"$0\")\n"
                           "echo \"$*\" >> \"$here/sbatch.log\"\n"
                           "head -n 1 \"$here/sbatch.ids\"\n"
                           "sed -i 1d \"$here/sbatch.ids\"\n");
    scripts_ = {dir_.path() + "/o/s/slurm/sweep.sbatch", dir_.path() + "/o/s/slurm/merge.sbatch"};
  }
  void Ids(const std::string& lines) { dir_.Write("bin/sbatch.ids", lines); }
  std::vector<std::string> Log() {
    return Lines(test_support::ReadFile(dir_.path() + "/bin/sbatch.log"));
  }

  test_support::ScratchDir dir_;
  std::string sbatch_;
  SlurmScripts scripts_;
};

TEST_F(FakeSbatchTest, SubmitsTheArrayThenTheMergeAfterIt) {
  Ids("101\n102;cluster\n");
  std::ostringstream out;
  const SubmittedJobs jobs = SubmitSlurmScripts(sbatch_, scripts_, out);
  EXPECT_EQ(jobs.sweep, "101");
  EXPECT_EQ(jobs.merge, "102");
  const std::string sweep = Quoted(scripts_.sweep.string());
  const std::string merge = Quoted(scripts_.merge.string());
  EXPECT_EQ(Log(), (std::vector<std::string>{
                       "--parsable " + scripts_.sweep.string(),
                       "--parsable --dependency=afterany:101 " + scripts_.merge.string()}));
  EXPECT_EQ(out.str(), "submitted job 101: " + Quoted(sbatch_) + " --parsable " + sweep +
                           "\nsubmitted job 102: " + Quoted(sbatch_) +
                           " --parsable --dependency=afterany:101 " + merge + "\n");
}

TEST_F(FakeSbatchTest, AFailedOrUnreadableSubmissionIsAnError) {
  std::ostringstream out;
  Ids("");  // prints nothing
  EXPECT_THROW(SubmitSlurmScripts(sbatch_, scripts_, out), Error);
  Ids("Submitted batch job 5\n");  // not --parsable's form
  try {
    SubmitSlurmScripts(sbatch_, scripts_, out);
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(
        std::string(error.what()).find("sbatch printed 'Submitted batch job 5\n', not a job id"),
        std::string::npos)
        << error.what();
  }
  const std::string failing = WriteProgram(dir_, "bin/failing", "exit 3\n");
  try {
    SubmitSlurmScripts(failing, scripts_, out);
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("failed (exit status 3): '" + failing),
              std::string::npos)
        << error.what();
  }
}

TEST_F(FakeSbatchTest, TheSubmitLineRunsAsPrinted) {
  Ids("7;cluster\n8\n");
  const std::string line = SubmitLine(scripts_);
  const auto [code, printed] =
      Shell("PATH=" + Quoted(dir_.path() + "/bin") + ":\"$PATH\"; " + line);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(printed, "8\n");
  EXPECT_EQ(Log(),
            (std::vector<std::string>{"--parsable " + scripts_.sweep.string(),
                                      "--dependency=afterany:7 " + scripts_.merge.string()}));
}

// The command line: `sweep --slurm` writes the scripts for this executable and runs nothing.
class SlurmCommandTest : public ::testing::Test {
 protected:
  std::string Study() const { return test_support::SourceDir() + "/tests/cluster/tiny_sweep.xml"; }
  std::string Slurm() const { return dir_.path() + "/o/tiny_sweep/slurm"; }
  test_support::ScratchDir dir_;
};

TEST_F(SlurmCommandTest, WritesTheScriptsAndHowToSubmitThem) {
  const CliResult result =
      Cli({"sweep", Study(), "--slurm", "3", "-j", "2", "-o", dir_.path() + "/o"});
  EXPECT_EQ(result.code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(
      FilesUnder(dir_.path() + "/o"),
      (std::vector<std::string>{"tiny_sweep/slurm/merge.sbatch", "tiny_sweep/slurm/sweep.sbatch"}));
  const SlurmScripts scripts{Slurm() + "/sweep.sbatch", Slurm() + "/merge.sbatch"};
  EXPECT_EQ(result.out, "tiny_sweep: 6 runs in 3 shards of 2 CPUs: wrote " +
                            scripts.sweep.string() + " and merge.sbatch\nsubmit them with\n  " +
                            SubmitLine(scripts) + "\n");
  const std::string sweep = test_support::ReadFile(scripts.sweep.string());
  EXPECT_NE(sweep.find(" sweep " + Quoted(fs::absolute(Study()).lexically_normal().string()) +
                       " --shard "),
            std::string::npos)
      << sweep;
  EXPECT_NE(sweep.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
}

TEST_F(SlurmCommandTest, WithoutJobsEachTaskTakesOneCpu) {
  const CliResult result = Cli({"sweep", Study(), "--slurm", "2", "-o", dir_.path() + "/o"});
  EXPECT_EQ(result.code, 0) << result.err;
  const std::string sweep = test_support::ReadFile(Slurm() + "/sweep.sbatch");
  EXPECT_NE(sweep.find("#SBATCH --cpus-per-task=1\n"), std::string::npos);
  EXPECT_NE(sweep.find(" -j 1\n"), std::string::npos);
}

TEST_F(SlurmCommandTest, SubmitsWithTheSbatchOnThePath) {
  const std::string sbatch = WriteProgram(dir_, "bin/sbatch",
                                          "echo \"$*\" >> \"$(dirname \"$0\")/sbatch.log\"\n"
                                          "echo 12\n");
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (dir_.path() + "/bin:" + path).c_str(), 1);
  const CliResult result =
      Cli({"sweep", Study(), "--slurm", "3", "--submit", "-o", dir_.path() + "/o"});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(result.code, 0) << result.err;
  EXPECT_EQ(Lines(test_support::ReadFile(dir_.path() + "/bin/sbatch.log")),
            (std::vector<std::string>{
                "--parsable " + Slurm() + "/sweep.sbatch",
                "--parsable --dependency=afterany:12 " + Slurm() + "/merge.sbatch"}));
  EXPECT_NE(result.out.find("\nsubmitted job 12: " + Quoted(sbatch) + " --parsable " +
                            Quoted(Slurm() + "/sweep.sbatch") + "\n"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("\nresults in " + dir_.path() +
                            "/o/tiny_sweep/ when job 12 has "
                            "finished; logs in " +
                            Slurm() + "/\n"),
            std::string::npos)
      << result.out;
}

TEST_F(SlurmCommandTest, WithoutSbatchSubmitSaysHowToSubmitElsewhere) {
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (dir_.path() + "/empty").c_str(), 1);
  const CliResult result =
      Cli({"sweep", Study(), "--slurm", "3", "--submit", "-o", dir_.path() + "/o"});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(result.code, 1);
  EXPECT_NE(result.err.find("error: --submit needs Slurm's sbatch, which is not on PATH; on a "
                            "machine with Slurm, submit the scripts with\n  jobid=$(sbatch"),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::exists(Slurm() + "/sweep.sbatch"));
}

TEST_F(SlurmCommandTest, UsageErrors) {
  const std::string out = dir_.path() + "/o";
  EXPECT_EQ(Cli({"sweep", Study(), "-o", out, "--submit"}).code, kExitUsage);
  EXPECT_EQ(Cli({"sweep", Study(), "-o", out, "--slurm", "0"}).code, kExitUsage);
  EXPECT_EQ(Cli({"sweep", Study(), "-o", out, "--slurm", "x"}).code, kExitUsage);
  EXPECT_EQ(Cli({"sweep", Study(), "-o", out, "--slurm", "2", "--shard", "0/2"}).code, kExitUsage);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SlurmCommandTest, AStudyErrorNamesTheStudy) {
  const CliResult result =
      Cli({"sweep", dir_.path() + "/missing.xml", "--slurm", "2", "-o", dir_.path() + "/o"});
  EXPECT_EQ(result.code, 1);
  EXPECT_NE(result.err.find("missing.xml"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir_.path() + "/o"));
}

// The jobs run the executable that wrote them.
TEST_F(SlurmCommandTest, TheScriptsRunThisExecutable) {
  const std::string out = dir_.path() + "/o";
  const std::string command = Quoted(BLOCKSIM_EXE) + " sweep " + Quoted(Study()) +
                              " --slurm 2 -o " + Quoted(out) + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string exe = Quoted(fs::canonical(BLOCKSIM_EXE).string());
  EXPECT_NE(test_support::ReadFile(Slurm() + "/sweep.sbatch").find("\nexec " + exe + " sweep "),
            std::string::npos);
  EXPECT_NE(test_support::ReadFile(Slurm() + "/merge.sbatch").find("\nexec " + exe + " merge "),
            std::string::npos);
}

}  // namespace
}  // namespace blocksim
