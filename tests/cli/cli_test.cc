// Usage and input errors: each kind of bad input gets its exit code and a message that names
// where it comes from; none of them crashes the CLI or writes an output file.

#include <gtest/gtest.h>

#include <regex>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class CliErrorsTest : public ::testing::Test {
 protected:
  // `run FILE -o <scratch>/out` with extra options.
  CliResult RunInto(const std::string& file, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", file, "-o", out_dir()};
    args.insert(args.end(), extra.begin(), extra.end());
    return Cli(args);
  }
  std::string out_dir() const { return dir_.path() + "/out"; }

  test_support::ScratchDir dir_;
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CliErrorsTest, HelpAndVersionSucceed) {
  const CliResult help = Cli({"--help"});
  EXPECT_EQ(help.code, kExitOk);
  for (const char* command : {"run", "validate", "blocks", "plot"}) {
    EXPECT_TRUE(Contains(help.out, command)) << help.out;
  }
  const CliResult run_help = Cli({"run", "--help"});
  EXPECT_EQ(run_help.code, kExitOk);
  EXPECT_TRUE(Contains(run_help.out, "--set")) << run_help.out;
  EXPECT_EQ(Cli({"--version"}).code, kExitOk);
}

TEST_F(CliErrorsTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Cli({}).code, kExitUsage);  // a command is required
  EXPECT_EQ(Cli({"simulate", "x.xml"}).code, kExitUsage);
  EXPECT_EQ(Cli({"run"}).code, kExitUsage);  // no file
  const CliResult unknown = RunInto(DataFile("ramp_integral.xml"), {"--frobnicate"});
  EXPECT_EQ(unknown.code, kExitUsage);
  EXPECT_TRUE(Contains(unknown.err, "--frobnicate")) << unknown.err;
  EXPECT_EQ(RunInto(DataFile("ramp_integral.xml"), {"--solver", "ode45"}).code, kExitUsage);
  EXPECT_EQ(RunInto(DataFile("ramp_integral.xml"), {"--stop", "-1"}).code, kExitUsage);
  EXPECT_EQ(RunInto(DataFile("ramp_integral.xml"), {"--step", "fast"}).code, kExitUsage);
  // A seed is a whole number in [0, 2^64): no sign, no wrap-around.
  EXPECT_EQ(RunInto(DataFile("ramp_integral.xml"), {"--seed", "-3"}).code, kExitUsage);
  EXPECT_EQ(RunInto(DataFile("ramp_integral.xml"), {"--seed", "18446744073709551616"}).code,
            kExitUsage);
  EXPECT_EQ(Cli({"plot", "signals.csv", "-o", "p.png"}).code, kExitUsage);  // no --y
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, TimesThatAreNotPositiveNumbersSaySoShortly) {
  for (const char* option : {"--stop", "--step", "--timeout"}) {
    for (const char* value : {"0", "abc", "-1", "inf", "nan"}) {
      const CliResult result = RunInto(DataFile("ramp_integral.xml"), {option, value});
      EXPECT_EQ(result.code, kExitUsage) << option << " " << value;
      EXPECT_TRUE(Contains(
          result.err, std::string("expected a positive number of seconds, got '") + value + "'"))
          << result.err;
      // CLI11's own range check printed its bounds, 2.2e-308 and 1.8e308, as 309-digit numbers.
      EXPECT_LT(result.err.size(), 200u) << result.err;
    }
  }
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, TolerancesThatAreNotPositiveNumbersSaySoShortly) {
  for (const char* option : {"--rtol", "--atol"}) {
    for (const char* value : {"0", "abc", "-1e-6", "inf", "nan"}) {
      const CliResult result = RunInto(DataFile("ramp_integral.xml"), {option, value});
      EXPECT_EQ(result.code, kExitUsage) << option << " " << value;
      EXPECT_TRUE(
          Contains(result.err, std::string("expected a positive tolerance, got '") + value + "'"))
          << result.err;
    }
  }
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
  const CliResult result = Cli({"simulate", DataFile("ramp_integral.xml")});
  EXPECT_EQ(result.code, kExitUsage);
  EXPECT_EQ(result.err,
            "blocksim: error: unknown command 'simulate' (commands: run, validate, blocks, plot, "
            "draw, report, sweep, merge, completion; blocksim --help describes them)\n");
}

TEST_F(CliErrorsTest, ADirectoryGivenAsAFileSaysSo) {
  const std::string folder = dir_.path() + "/folder";
  std::filesystem::create_directories(folder);
  for (const CliResult& result :
       {RunInto(folder), Cli({"validate", folder}),
        Cli({"plot", folder, "--y", "a", "-o", dir_.path() + "/p.png"})}) {
    EXPECT_EQ(result.code, kExitFailure);
    EXPECT_TRUE(
        Contains(result.err, folder + ": error: '" + folder + "' is a directory; expected a file"))
        << result.err;
  }
  const CliResult device = Cli({"validate", "/dev/zero"});  // would never end
  EXPECT_EQ(device.code, kExitFailure);
  EXPECT_TRUE(Contains(device.err, "is not a regular file")) << device.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, SetWithoutEqualsIsAUsageError) {
  const CliResult result = RunInto(DataFile("first_order.xml"), {"--set", "omega0"});
  EXPECT_EQ(result.code, kExitUsage);
  EXPECT_TRUE(Contains(result.err, "NAME=VALUE")) << result.err;
  EXPECT_EQ(RunInto(DataFile("first_order.xml"), {"--set", "=5"}).code, kExitUsage);
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, SetOfAnUnknownParameterOrABadExpressionFails) {
  const CliResult unknown = RunInto(DataFile("first_order.xml"), {"--set", "omega9=5"});
  EXPECT_EQ(unknown.code, kExitFailure);
  EXPECT_TRUE(Contains(unknown.err, "omega9")) << unknown.err;
  const CliResult bad = RunInto(DataFile("first_order.xml"), {"--set", "omega0=5*"});
  EXPECT_EQ(bad.code, kExitFailure);
  EXPECT_TRUE(Contains(bad.err, "omega0")) << bad.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, MissingFile) {
  const std::string missing = dir_.path() + "/missing.xml";
  const CliResult result = RunInto(missing);
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(Contains(result.err, missing)) << result.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, MalformedXmlNamesLineAndColumn) {
  const CliResult result = RunInto(DataFile("malformed.xml"));
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(std::regex_search(result.err, std::regex(R"(malformed\.xml:\d+:\d+: error: )")))
      << result.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, UnknownBlockTypeNamesItsElementAndTheNearestType) {
  const CliResult result = RunInto(DataFile("unknown_block.xml"));
  EXPECT_EQ(result.code, kExitFailure);
  // The <block type="Integrater"> element is on line 6.
  EXPECT_TRUE(std::regex_search(result.err, std::regex(R"(unknown_block\.xml:6:\d+: error: )")))
      << result.err;
  EXPECT_TRUE(Contains(result.err, "Integrater")) << result.err;
  EXPECT_TRUE(Contains(result.err, "Integrator")) << result.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, CompileErrorNamesTheBlock) {
  const CliResult result = RunInto(DataFile("unconnected.xml"));
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(std::regex_search(result.err, std::regex(R"(unconnected\.xml:\d+:\d+: error: )")))
      << result.err;
  EXPECT_TRUE(FilesUnder(out_dir()).empty());
}

TEST_F(CliErrorsTest, OneBadFileDoesNotStopTheOthers) {
  const CliResult result =
      Cli({"run", DataFile("unknown_block.xml"), DataFile("ramp_integral.xml"), "-o", out_dir()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(Contains(result.out, "ramp_integral: ")) << result.out;
  EXPECT_TRUE(std::filesystem::exists(out_dir() + "/ramp_integral/metrics.json"));
}

TEST_F(CliErrorsTest, TwoDiagramsOfOneNameAreRefused) {
  const CliResult result =
      Cli({"run", DataFile("ramp_integral.xml"), DataFile("ramp_integral.xml"), "-o", out_dir()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(Contains(result.err, "also named 'ramp_integral'")) << result.err;
}

TEST_F(CliErrorsTest, ValidateReportsEachFile) {
  const CliResult result =
      Cli({"validate", DataFile("ramp_integral.xml"), DataFile("unknown_block.xml")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(Contains(result.out, DataFile("ramp_integral.xml") + ": ok\n")) << result.out;
  EXPECT_FALSE(Contains(result.out, "unknown_block")) << result.out;
  EXPECT_TRUE(Contains(result.err, "unknown_block.xml:6:")) << result.err;
  EXPECT_EQ(Cli({"validate", DataFile("first_order.xml")}).code, kExitOk);
}

TEST_F(CliErrorsTest, BlocksListsAndDescribesTypes) {
  const CliResult list = Cli({"blocks"});
  EXPECT_EQ(list.code, kExitOk);
  EXPECT_TRUE(Contains(list.out, "Integrator")) << list.out;
  const CliResult itae = Cli({"blocks", "Itae"});
  EXPECT_EQ(itae.code, kExitOk);
  EXPECT_TRUE(std::regex_search(itae.out, std::regex(R"(\n +J +output +1 .*none\n)"))) << itae.out;
  const CliResult unknown = Cli({"blocks", "Integrater"});
  EXPECT_EQ(unknown.code, kExitFailure);
  EXPECT_TRUE(Contains(unknown.err, "did you mean 'Integrator'")) << unknown.err;
}

}  // namespace
}  // namespace blocksim
