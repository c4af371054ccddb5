// `blocksim plot`: any CSV through the renderer.

#include <gtest/gtest.h>
#include <png.h>

#include <regex>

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

}  // namespace
}  // namespace blocksim
