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
  // An earlier figure of the same name is not this run's to delete; metrics.json marks it stale.
  dir_.Write("out/blow_up/x.png", "stale");
  const CliResult result = Cli({"run", DataFile("blow_up.xml"), "-o", Out("out")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_EQ(result.out, "");
  EXPECT_TRUE(std::regex_search(result.err, std::regex("blow_up.*error: "))) << result.err;
  // Only complete files, no temporary left behind, no new figure.
  EXPECT_EQ(FilesUnder(Out("out/blow_up")),
            (std::vector<std::string>{"metrics.json", "signals.csv", "x.png"}));
  EXPECT_EQ(test_support::ReadFile(Out("out/blow_up/x.png")), "stale");

  const CsvTable signals = ReadCsv(Out("out/blow_up/signals.csv"));
  ASSERT_GT(signals.rows(), 10u);
  // x = 1 / (1 - t) was followed up to near the singularity at t = 1.
  EXPECT_DOUBLE_EQ(signals.columns[1][0], 1.0);
  EXPECT_NEAR(signals.columns[1][10], 1 / (1 - 0.1), 1e-6);
  EXPECT_LE(signals.columns[0].back(), 1.1);

  const auto metrics =
      nlohmann::json::parse(test_support::ReadFile(Out("out/blow_up/metrics.json")));
  EXPECT_EQ(metrics["status"], "error");
  EXPECT_EQ(metrics["stale"], nlohmann::json({"x.png"}));
  EXPECT_EQ(metrics["kept"], nlohmann::json({"signals.csv", "metrics.json"}));
  EXPECT_EQ(metrics["time_reached"], metrics["run"]["end_time"]);
  ASSERT_TRUE(metrics.contains("error"));
  EXPECT_NE(metrics["error"].get<std::string>().find("error: "), std::string::npos);
  ASSERT_TRUE(metrics["error_time"].is_number());
  EXPECT_GT(metrics["error_time"].get<double>(), 0.9);
  EXPECT_LE(metrics["error_time"].get<double>(), 1.1);
  EXPECT_GT(metrics["run"]["steps"].get<long>(), 10);
}

TEST_F(RunTest, CsvUnitsPutsEachColumnsUnitIntoTheHeader) {
  const std::string diagram = DataFile("clock_units.xml");
  ASSERT_EQ(Cli({"run", diagram, "-o", Out("plain"), "-q"}).code, kExitOk);
  ASSERT_EQ(Cli({"run", diagram, "-o", Out("units"), "-q", "--csv-units"}).code, kExitOk);
  EXPECT_EQ(test_support::ReadFile(Out("plain/clock_units/signals.csv")),
            "time,t_clock,c\n0,0,3\n0.01,0.01,3\n0.02,0.02,3\n");
  EXPECT_EQ(test_support::ReadFile(Out("units/clock_units/signals.csv")),
            "time [s],t_clock [s],c\n0,0,3\n0.01,0.01,3\n0.02,0.02,3\n");
  // blocksim's own reader takes the unit apart again.
  const CsvTable table = ReadCsv(Out("units/clock_units/signals.csv"));
  EXPECT_EQ(table.names, (std::vector<std::string>{"time", "t_clock", "c"}));
  EXPECT_EQ(table.units, (std::vector<std::string>{"s", "s", ""}));
}

TEST_F(RunTest, ALogNameThatClashesWithAVectorsColumnIsRefusedByValidate) {
  // Mux's y is a vector, logged as y[0] and y[1]; a scalar logged as "y[1]" would repeat one.
  const std::string diagram = dir_.Write("clash.xml", R"(<diagram name="clash">
  <simulation solver="euler" stop="0.02" step="0.01"/>
  <blocks>
    <block name="a" type="Constant" value="1"/>
    <block name="m" type="Mux"/>
  </blocks>
  <connections>
    <connect from="a.y" to="m.u1"/>
    <connect from="a.y" to="m.u2"/>
  </connections>
  <log>
    <signal port="m.y" as="y"/>
    <signal port="a.y" as="y[1]"/>
  </log>
</diagram>)");
  const CliResult result = Cli({"validate", diagram});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(diagram +
                            ":13:5: error: signal column 'y[1]' is also a column of "
                            "the signal 'y' logged at " +
                            diagram + ":12:5"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(Cli({"run", diagram, "-o", Out("out"), "-q"}).code, kExitFailure);
  EXPECT_FALSE(std::filesystem::exists(Out("out")));
}

}  // namespace
}  // namespace blocksim
