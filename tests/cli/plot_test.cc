// `blocksim plot`: any CSV through the renderer.

#include <gtest/gtest.h>
#include <png.h>

#include <regex>

#include "apps/csv_reader.h"
#include "apps/plot_command.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class PlotTest : public ::testing::Test {
 protected:
  std::string Csv(const std::string& text) { return dir_.Write("data.csv", text); }
  std::string Png() const { return dir_.path() + "/plot.png"; }
  test_support::ScratchDir dir_;
};

std::string kThreeColumns = "time,a,b\n0,0,1\n0.5,0.25,0.5\n1,1,0\n";

TEST_F(PlotTest, WritesAPngOfTheRequestedSize) {
  const CliResult result = Cli({"plot", Csv(kThreeColumns), "--y", "a,b", "-o", Png(), "--title",
                                "t", "--width", "300", "--height", "200"});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&image, Png().c_str()));
  EXPECT_EQ(image.width, 300u);
  EXPECT_EQ(image.height, 200u);
  png_image_free(&image);
}

TEST_F(PlotTest, AnotherColumnCanBeX) {
  EXPECT_EQ(Cli({"plot", Csv(kThreeColumns), "--x", "a", "--y", "b", "-o", Png()}).code, kExitOk);
  EXPECT_TRUE(std::filesystem::exists(Png()));
}

TEST_F(PlotTest, UnknownColumnsAreErrors) {
  const CliResult y = Cli({"plot", Csv(kThreeColumns), "--y", "a,c", "-o", Png()});
  EXPECT_EQ(y.code, kExitFailure);
  EXPECT_NE(y.err.find("'c'"), std::string::npos) << y.err;
  EXPECT_NE(y.err.find("data.csv"), std::string::npos) << y.err;
  EXPECT_EQ(Cli({"plot", Csv(kThreeColumns), "--x", "t", "--y", "a", "-o", Png()}).code,
            kExitFailure);
  EXPECT_FALSE(std::filesystem::exists(Png()));
}

TEST_F(PlotTest, BadCsvNamesLineAndColumn) {
  const CliResult result = Cli({"plot", Csv("time,a\n0,1\n1,oops\n"), "--y", "a", "-o", Png()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_TRUE(std::regex_search(result.err, std::regex(R"(data\.csv:3:3: error: )"))) << result.err;
  EXPECT_FALSE(std::filesystem::exists(Png()));
}

TEST_F(PlotTest, EmptyDataAndMissingFilesAreErrors) {
  EXPECT_EQ(Cli({"plot", Csv("time,a\n"), "--y", "a", "-o", Png()}).code, kExitFailure);
  EXPECT_EQ(Cli({"plot", dir_.path() + "/none.csv", "--y", "a", "-o", Png()}).code, kExitFailure);
  EXPECT_FALSE(std::filesystem::exists(Png()));
}

TEST_F(PlotTest, OnlyPngNamesAreWritten) {
  for (const char* name : {"/plot.jpg", "/plot.svg", "/plot"}) {
    const CliResult result =
        Cli({"plot", Csv(kThreeColumns), "--y", "a", "-o", dir_.path() + name});
    EXPECT_EQ(result.code, kExitFailure);
    EXPECT_NE(result.err.find("plot writes PNG images only"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir_.path() + name));
  }
}

TEST_F(PlotTest, BlanksAroundColumnNamesAreIgnored) {
  ASSERT_EQ(Cli({"plot", Csv(kThreeColumns), "--y", "a,b", "-o", Png()}).code, kExitOk);
  const std::string spaced = dir_.path() + "/spaced.png";
  const CliResult result =
      Cli({"plot", Csv(kThreeColumns), "--x", " time", "--y", "a, b ", "-o", spaced});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  EXPECT_TRUE(test_support::ReadFile(spaced) == test_support::ReadFile(Png()));
}

TEST_F(PlotTest, QuotedHeadersAreReadAsRfc4180QuotesThem) {
  ASSERT_EQ(Cli({"plot", Csv(kThreeColumns), "--y", "a,b", "-o", Png()}).code, kExitOk);
  const std::string quoted = dir_.path() + "/quoted.png";
  const std::string csv =
      dir_.Write("quoted.csv", "\"time\",\"a\",b\n0,0,1\n0.5,0.25,0.5\n1,1,0\n");
  const CliResult result = Cli({"plot", csv, "--y", "a,b", "-o", quoted});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  EXPECT_TRUE(test_support::ReadFile(quoted) == test_support::ReadFile(Png()));
  const CsvTable table = ReadCsv(dir_.Write("comma.csv", "time,\"x, \"\"y\"\"\"\n0,1\n"));
  EXPECT_EQ(table.names, (std::vector<std::string>{"time", "x, \"y\""}));
}

TEST_F(PlotTest, ASingleSeriesIsLabelledByItsColumnAndUnit) {
  const CsvTable table = ReadCsv(Csv("time [s],omega [rad/s],u\n0,1,2\n1,2,3\n"));
  PlotOptions options;
  options.y = {"omega"};
  const FigureSpec one = PlotFigureSpec(options, table);
  ASSERT_EQ(one.axes.size(), 1u);
  EXPECT_EQ(one.axes[0].xlabel, "time [s]");
  EXPECT_EQ(one.axes[0].ylabel, "omega [rad/s]");
  EXPECT_EQ(one.axes[0].legend, "best");
  ASSERT_EQ(one.axes[0].lines.size(), 1u);
  EXPECT_EQ(one.axes[0].lines[0].label, "omega [rad/s]");
  // With two series the y axis has no one name; --ylabel gives it one.
  options.y = {"omega", "u"};
  EXPECT_EQ(PlotFigureSpec(options, table).axes[0].ylabel, "");
  options.ylabel = "signals";
  EXPECT_EQ(PlotFigureSpec(options, table).axes[0].ylabel, "signals");
  EXPECT_EQ(PlotFigureSpec(options, table).axes[0].lines[1].label, "u");
  // And the whole command draws it.
  EXPECT_EQ(
      Cli({"plot", Csv("time [s],omega [rad/s]\n0,1\n1,2\n"), "--y", "omega", "-o", Png()}).code,
      kExitOk);
}

}  // namespace
}  // namespace blocksim
