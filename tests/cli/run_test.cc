// What `blocksim run` leaves on disk: the same bytes for --set as for an edited file, complete
// files only, and what a run that fails part-way keeps.

#include <gtest/gtest.h>
#include <png.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "apps/csv_reader.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class RunTest : public ::testing::Test {
 protected:
  std::string Out(const std::string& name) const { return dir_.path() + "/" + name; }
  test_support::ScratchDir dir_;
};

// Width and height of a PNG, after decoding all of it.
std::pair<int, int> PngSize(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {-1, -1};
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {-2, -2};
  return {static_cast<int>(image.width), static_cast<int>(image.height)};
}

TEST_F(RunTest, SetGivesTheBytesOfAnEditedFile) {
  std::string text = test_support::ReadFile(DataFile("first_order.xml"));
  const std::string original = "name=\"omega0\" value=\"10\"";
  const size_t at = text.find(original);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, original.size(), "name=\"omega0\" value=\"50\"");
  const std::string edited = dir_.Write("edited/first_order.xml", text);

  ASSERT_EQ(
      Cli({"run", DataFile("first_order.xml"), "--set", "omega0=50", "-o", Out("set"), "-q"}).code,
      kExitOk);
  ASSERT_EQ(Cli({"run", edited, "-o", Out("edited"), "-q"}).code, kExitOk);
  ASSERT_EQ(Cli({"run", DataFile("first_order.xml"), "-o", Out("plain"), "-q"}).code, kExitOk);

  const std::string with_set = test_support::ReadFile(Out("set/first_order/signals.csv"));
  ASSERT_FALSE(with_set.empty());
  EXPECT_TRUE(with_set == test_support::ReadFile(Out("edited/first_order/signals.csv")));
  // And the parameter matters: without --set the lag is slower.
  EXPECT_FALSE(with_set == test_support::ReadFile(Out("plain/first_order/signals.csv")));
}

TEST_F(RunTest, SetAcceptsAnExpression) {
  ASSERT_EQ(
      Cli({"run", DataFile("first_order.xml"), "--set", "omega0=5*10", "-o", Out("expr"), "-q"})
          .code,
      kExitOk);
  ASSERT_EQ(
      Cli({"run", DataFile("first_order.xml"), "--set", "omega0=50", "-o", Out("set"), "-q"}).code,
      kExitOk);
  EXPECT_TRUE(test_support::ReadFile(Out("expr/first_order/signals.csv")) ==
              test_support::ReadFile(Out("set/first_order/signals.csv")));
}

TEST_F(RunTest, WritesSignalsMetricsAndFigures) {
  const CliResult result = Cli({"run", DataFile("ramp_integral.xml"), "-o", Out("out")});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  EXPECT_EQ(result.err, "");  // no terminal: nothing but errors
  EXPECT_TRUE(std::regex_search(result.out, std::regex("^ramp_integral: \\d+ steps, .* s -> .*"
                                                       "out/ramp_integral/\n$")))
      << result.out;
  EXPECT_EQ(FilesUnder(Out("out/ramp_integral")),
            (std::vector<std::string>{"metrics.json", "signals.csv", "x.png"}));
  EXPECT_EQ(PngSize(Out("out/ramp_integral/x.png")), std::make_pair(320, 240));
  const CsvTable signals = ReadCsv(Out("out/ramp_integral/signals.csv"));
  EXPECT_EQ(signals.names, (std::vector<std::string>{"time", "x", "r"}));
}

TEST_F(RunTest, QuietPrintsNothing) {
  const CliResult result = Cli({"run", DataFile("ramp_integral.xml"), "-o", Out("out"), "-q"});
  EXPECT_EQ(result.code, kExitOk);
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err, "");
}

TEST_F(RunTest, AProgressBarOnlyOnATerminalAndNotWhenQuiet) {
  const Terminal terminal{.stderr_is_terminal = true};
  const CliResult shown = Cli({"run", DataFile("ramp_integral.xml"), "-o", Out("out")}, terminal);
  EXPECT_EQ(shown.code, kExitOk);
  EXPECT_EQ(shown.err.rfind("\rramp_integral [", 0), 0u) << shown.err;
  EXPECT_EQ(shown.err.back(), '\r');  // erased before the summary is printed
  const CliResult quiet =
      Cli({"run", DataFile("ramp_integral.xml"), "-o", Out("out"), "-q"}, terminal);
  EXPECT_EQ(quiet.err, "");
}

TEST_F(RunTest, CommandLineSettingsReplaceTheDiagrams) {
  ASSERT_EQ(Cli({"run", DataFile("ramp_integral.xml"), "-o", Out("out"), "-q", "--stop", "0.5",
                 "--step", "0.05", "--solver", "euler"})
                .code,
            kExitOk);
  const CsvTable signals = ReadCsv(Out("out/ramp_integral/signals.csv"));
  ASSERT_GT(signals.rows(), 0u);
  EXPECT_DOUBLE_EQ(signals.columns[0].back(), 0.5);
  EXPECT_EQ(signals.rows(), 11u);  // t = 0, 0.05, ..., 0.5
  const auto metrics =
      nlohmann::json::parse(test_support::ReadFile(Out("out/ramp_integral/metrics.json")));
  EXPECT_EQ(metrics["run"]["solver"], "euler");
  EXPECT_EQ(metrics["run"]["stop"], 0.5);
  EXPECT_EQ(metrics["run"]["step"], 0.05);
}

TEST_F(RunTest, AFailedRunKeepsWhatItComputedAndWritesWholeFiles) {
  // An earlier figure of the same name must not survive next to the failed run's metrics.
  dir_.Write("out/blow_up/x.png", "stale");
  const CliResult result = Cli({"run", DataFile("blow_up.xml"), "-o", Out("out")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_EQ(result.out, "");
  EXPECT_TRUE(std::regex_search(result.err, std::regex("blow_up.*error: "))) << result.err;
  // Only complete files, no temporary left behind, no figure.
  EXPECT_EQ(FilesUnder(Out("out/blow_up")),
            (std::vector<std::string>{"metrics.json", "signals.csv"}));

  const CsvTable signals = ReadCsv(Out("out/blow_up/signals.csv"));
  ASSERT_GT(signals.rows(), 10u);
  // x = 1 / (1 - t) was followed up to near the singularity at t = 1.
  EXPECT_DOUBLE_EQ(signals.columns[1][0], 1.0);
  EXPECT_NEAR(signals.columns[1][10], 1 / (1 - 0.1), 1e-6);
  EXPECT_LE(signals.columns[0].back(), 1.1);

  const auto metrics =
      nlohmann::json::parse(test_support::ReadFile(Out("out/blow_up/metrics.json")));
  ASSERT_TRUE(metrics.contains("error"));
  EXPECT_NE(metrics["error"].get<std::string>().find("error: "), std::string::npos);
  ASSERT_TRUE(metrics["error_time"].is_number());
  EXPECT_GT(metrics["error_time"].get<double>(), 0.9);
  EXPECT_LE(metrics["error_time"].get<double>(), 1.1);
  EXPECT_GT(metrics["run"]["steps"].get<long>(), 10);
}

}  // namespace
}  // namespace blocksim
