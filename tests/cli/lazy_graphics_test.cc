// Graphics only when drawn: the commands that draw nothing never load Mesa (and LLVM with it),
// and the first figure does. A binary of its own, since whether the library is loaded is a
// property of the whole process.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "renderer/gl_library.h"
#include "tests/cli/cli_fixture.h"
#include "tests/support/mapped_libraries.h"

namespace blocksim {
namespace {

bool MesaMapped() { return test_support::LibraryMapped("libOSMesa"); }

TEST(LazyGraphics, OnlyTheFirstFigureLoadsMesa) {
  test_support::ScratchDir dir;
  const std::string diagram = DataFile("ramp_integral.xml");  // one figure, x.png
  const std::string out = dir.path() + "/out";
  const std::string figure = out + "/ramp_integral/x.png";

  EXPECT_EQ(Cli({"--version"}).code, 0);
  EXPECT_EQ(Cli({"blocks"}).code, 0);
  EXPECT_EQ(Cli({"validate", diagram}).code, 0);
  const CliResult quiet_run = Cli({"run", diagram, "--no-figures", "-o", out});
  EXPECT_EQ(quiet_run.code, 0) << quiet_run.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/ramp_integral/signals.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/ramp_integral/metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(figure));
  EXPECT_FALSE(renderer::GlLibraryLoaded());
  EXPECT_FALSE(MesaMapped());
  // Nor does a run of a diagram without figures: only a run that will draw opens the library
  // beside its simulation (renderer/gl_preload.h).
  const CliResult plain_run = Cli({"run", DataFile("first_order.xml"), "-o", out});
  EXPECT_EQ(plain_run.code, 0) << plain_run.err;
  EXPECT_FALSE(renderer::GlLibraryLoaded());
  EXPECT_FALSE(MesaMapped());

  const CliResult drawn = Cli({"run", diagram, "-o", out});
  EXPECT_EQ(drawn.code, 0) << drawn.err;
  EXPECT_TRUE(std::filesystem::exists(figure));
  EXPECT_TRUE(renderer::GlLibraryLoaded());
  EXPECT_TRUE(MesaMapped());

  // A run without figures deletes nothing it did not write: the earlier run's figure stays, listed
  // as stale in metrics.json, since it would not match the new signals.
  EXPECT_EQ(Cli({"run", diagram, "--no-figures", "-o", out}).code, 0);
  EXPECT_TRUE(std::filesystem::exists(figure));
  EXPECT_NE(test_support::ReadFile(out + "/ramp_integral/metrics.json").find("\"stale\""),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/ramp_integral/signals.csv"));
}

}  // namespace
}  // namespace blocksim
