// Command-line conventions, through the executable as a shell runs it: --version on every
// command, `-` as FILE for the standard input, bash completion, and a --seed that says which
// seeds it cannot change.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "apps/version.h"
#include "core/base/hash64.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class ConventionsTest : public ::testing::Test {
 protected:
  // Runs `script` in sh inside the scratch folder, with `blocksim` naming the executable.
  CliResult Shell(const std::string& script) {
    const std::string out = Path("stdout"), err = Path("stderr");
    const std::string command = "cd '" + dir_.path() +
                                "' && blocksim() { '" BLOCKSIM_EXE "' \"$@\"; } && { " + script +
                                "; } >'" + out + "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status)) << script;
    return {WEXITSTATUS(status), test_support::ReadFile(out), test_support::ReadFile(err)};
  }
  // What bash completes for the words `line` (the last one being completed), one per line.
  std::string Complete(const std::string& line) {
    EXPECT_EQ(Shell("blocksim completion bash > completion.bash").code, 0);
    dir_.Write("complete.sh", "source ./completion.bash\nCOMP_WORDS=(" + line +
                                  ")\nCOMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n_blocksim\n"
                                  "printf '%s\\n' \"${COMPREPLY[@]}\"\n");
    return Shell("bash complete.sh").out;
  }
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  test_support::ScratchDir dir_;
};

TEST_F(ConventionsTest, EveryCommandPrintsTheVersion) {
  for (const char* command :
       {"run", "validate", "blocks", "plot", "draw", "report", "sweep", "merge", "completion"}) {
    const CliResult result = Cli({command, "--version"});
    EXPECT_EQ(result.code, kExitOk) << command << result.err;
    EXPECT_EQ(result.out, std::string("blocksim ") + kBlocksimVersion + "\n") << command;
  }
}

TEST_F(ConventionsTest, ADashReadsTheDiagramFromStandardInput) {
  // The model is named relative to the working directory (the scratch folder), not to the
  // folder the diagram's text came from.
  std::filesystem::copy_file(
      test_support::SourceDir() + "/tests/loader/data/models/first_order.xml", Path("lag.xml"));
  dir_.Write("sub/piped.xml", R"(<diagram name="piped">
  <simulation solver="rk4" stop="0.5" step="0.01"/>
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="lag" type="model" src="lag.xml" tau="0.1"/>
  </blocks>
  <connections><connect from="one.y" to="lag.r"/></connections>
  <log><signal port="lag.y" as="y"/></log>
</diagram>
)");
  const CliResult validate = Shell("blocksim validate - < sub/piped.xml");
  EXPECT_EQ(validate.code, 0) << validate.err;
  EXPECT_EQ(validate.out, "-: ok\n");
  const CliResult run = Shell("blocksim run - -o out -q < sub/piped.xml");
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(FilesUnder(Path("out")),
            (std::vector<std::string>{"piped/metrics.json", "piped/signals.csv"}));
  // metrics.json hashes the text that was run.
  char hash[32];
  std::snprintf(
      hash, sizeof hash, "fnv1a64:%016llx",
      static_cast<unsigned long long>(Fnv1a64(test_support::ReadFile(Path("sub/piped.xml")))));
  EXPECT_EQ(
      nlohmann::json::parse(test_support::ReadFile(Path("out/piped/metrics.json")))["content_hash"],
      hash);
  // From its own file, the diagram looks for sub/lag.xml.
  EXPECT_EQ(Shell("blocksim validate sub/piped.xml").code, 1);
}

TEST_F(ConventionsTest, StandardInputErrorsNameIt) {
  const CliResult malformed = Shell("echo '<diagram>' | blocksim validate -");
  EXPECT_EQ(malformed.code, 1);
  EXPECT_EQ(malformed.err.rfind("<stdin>:", 0), 0u) << malformed.err;
  // A name-less diagram from the standard input writes into DIR/stdin/.
  const CliResult unnamed = Shell("sed 's/ name=\"ramp_integral\"//' '" +
                                  DataFile("ramp_integral.xml") + "' | blocksim run - -o out -q");
  EXPECT_EQ(unnamed.code, 0) << unnamed.err;
  EXPECT_TRUE(std::filesystem::exists(Path("out/stdin/signals.csv")));
  const CliResult endless = Shell("blocksim validate - < /dev/zero");
  EXPECT_EQ(endless.code, 1);
  EXPECT_NE(endless.err.find("<stdin>: error: the standard input holds more than 64 MiB"),
            std::string::npos)
      << endless.err;
}

TEST_F(ConventionsTest, BashCompletesCommandsOptionsAndSolvers) {
  EXPECT_EQ(Complete("blocksim r"), "run\nreport\n");
  EXPECT_EQ(Complete("blocksim run --max"), "--max-steps\n--max-log-rows\n");
  EXPECT_EQ(Complete("blocksim run diagram.xml --so"), "--solver\n");
  EXPECT_EQ(Complete("blocksim run --solver r"), "rk4\nrosenbrock4\n");
  EXPECT_EQ(Complete("blocksim sweep --sh"), "--shard\n");
  dir_.Write("fig.xml", "");
  EXPECT_EQ(Complete("blocksim validate fi"), "fig.xml\n");
  // Only bash has a script.
  const CliResult zsh = Cli({"completion", "zsh"});
  EXPECT_EQ(zsh.code, kExitUsage);
  EXPECT_NE(zsh.err.find("zsh not in {bash}"), std::string::npos) << zsh.err;
}

// Two drives of one model seeded through its parameter noise_seed, given once at the top as in
// Fig. 5, beside a noise whose seed is left to the run seed.
std::string TwoDrives() {
  return R"(<diagram name="drives">
  <parameters><parameter name="noise_seed" value="1"/></parameters>
  <simulation solver="rk4" stop="0.05" step="0.01"/>
  <blocks>
    <block name="a" type="model" src="drive.xml" seed="noise_seed"/>
    <block name="b" type="model" src="drive.xml" seed="noise_seed"/>
    <block name="c" type="model" src="drive.xml"/>
    <block name="free" type="GaussianNoise" variance="1" period="0.01"/>
  </blocks>
  <log><signal port="a.y" as="a"/><signal port="free.y" as="free"/></log>
</diagram>
)";
}

TEST_F(ConventionsTest, SeedSaysWhichSeedsTheDiagramSets) {
  dir_.Write("drive.xml", R"(<model name="drive">
  <parameters><parameter name="seed" value="3"/></parameters>
  <ports><outport name="y"/></ports>
  <blocks><block name="noise" type="GaussianNoise" variance="1" period="0.01" seed="seed"/></blocks>
  <connections><connect from="noise.y" to="y"/></connections>
</model>
)");
  const std::string diagram = dir_.Write("drives.xml", TwoDrives());
  // metrics.json of a run of the diagram with `extra` options.
  const auto metrics_of = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", diagram, "-o", Path("out"), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(Cli(args).code, kExitOk);
    return nlohmann::json::parse(test_support::ReadFile(Path("out/drives/metrics.json")));
  };
  const CliResult run = Cli({"run", diagram, "-o", Path("out"), "-q", "--seed", "2"});
  EXPECT_EQ(run.code, kExitOk);
  EXPECT_EQ(run.err,
            "blocksim: warning: drives: --seed 2 does not change the seeds the diagram sets: "
            "a/noise.seed, b/noise.seed, c/noise.seed (change them with --set noise_seed=N, "
            "--set c.seed=N)\n");
  const nlohmann::json at_2 = metrics_of({"--seed", "2"});
  EXPECT_EQ(at_2["seeds_set_by_diagram"],
            nlohmann::json::parse(R"({"a/noise.seed": "noise_seed", "b/noise.seed": "noise_seed",
                                      "c/noise.seed": "c.seed"})"));
  // The seed left unset follows the run seed; the others do not.
  const nlohmann::json at_5 = metrics_of({"--seed", "5"});
  EXPECT_NE(at_5["seeds"]["free.seed"], at_2["seeds"]["free.seed"]);
  EXPECT_EQ(at_5["seeds"]["a/noise.seed"], 1);
  // The --set the warning names changes both drives' noise, alike.
  const nlohmann::json set = metrics_of({"--set", "noise_seed=8"});
  EXPECT_EQ(set["seeds"]["a/noise.seed"], 8);
  EXPECT_EQ(set["seeds"]["b/noise.seed"], 8);
  // Without --seed there is nothing to warn of.
  EXPECT_EQ(Cli({"run", diagram, "-o", Path("out"), "-q"}).err, "");
}

TEST_F(ConventionsTest, AStudyRunsOwnSeedIsNoSeedFlag) {
  // lag_sweep's diagram seeds its noise through noise_seed, which the study sets per run; the
  // run seed it also gives is not a --seed to warn of.
  const CliResult run =
      Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index", "0", "-o", Path("out"), "-q"});
  EXPECT_EQ(run.code, kExitOk);
  EXPECT_EQ(run.err, "");
  const CliResult seeded = Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index", "0", "-o",
                                Path("out"), "-q", "--seed", "3"});
  EXPECT_NE(seeded.err.find("--seed 3 does not change the seeds the diagram sets: noise.seed"),
            std::string::npos)
      << seeded.err;
}

TEST_F(ConventionsTest, SeedOnFigureFiveNamesItsNoiseSeed) {
  const CliResult run =
      Cli({"run", test_support::SourceDir() + "/diagrams/paper/fig5_noise.xml", "-o", Path("out"),
           "-q", "--no-figures", "--stop", "0.01", "--seed", "2"});
  EXPECT_EQ(run.code, kExitOk) << run.err;
  EXPECT_EQ(run.err,
            "blocksim: warning: fig5_noise: --seed 2 does not change the seeds the diagram sets: "
            "nleso_drive/noise.seed, leso_drive/noise.seed (change them with --set "
            "noise_seed=N)\n");
}

}  // namespace
}  // namespace blocksim
