// Library blocks as a diagram file writes them: the CSV files they read are named relative to
// the diagram's or model's folder, whatever the working directory; a file's error names its
// line; Compare's relation words need no XML escape.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "blocks/standard_blocks.h"
#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"
#include "tests/support/error_expectations.h"
#include "tests/support/scratch_dir.h"

namespace blocksim {
namespace {

// Runs the diagram at `path` from the working directory `directory`, which it then restores.
SignalLog RunFrom(const std::string& directory, const std::string& path) {
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(directory);
  try {
    LoadedFile file = LoadDiagram(path, StandardBlocks());
    CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
    Simulator simulator(model, file.loaded.config, file.loaded.logs);
    simulator.Run();
    std::filesystem::current_path(before);
    return simulator.log();
  } catch (...) {
    std::filesystem::current_path(before);
    throw;
  }
}

double At(const SignalLog& log, double time, const std::string& column) {
  for (size_t row = 0; row < log.rows(); ++row) {
    if (std::abs(log.times()[row] - time) < 1e-12) return log.value(row, log.FindColumn(column));
  }
  ADD_FAILURE() << "no row at t = " << time;
  return NAN;
}

class DiagramFiles : public ::testing::Test {
 protected:
  DiagramFiles() {
    // series.csv: s = 2t on [0, 1]; table.csv: 5 x; models/grid.csv: u1 * u2 on the unit square.
    files_.Write("project/series.csv", "t, s\n0, 0\n1, 2\n");
    files_.Write("project/table.csv", "x, y\n0, 0\n2, 10\n");
    files_.Write("project/models/grid.csv", "0, 0, 1\n0, 0, 0\n1, 0, 1\n");
    files_.Write("project/models/product.xml",
                 "<model name=\"product\">\n"
                 "  <ports><inport name=\"u\"/><outport name=\"y\"/></ports>\n"
                 "  <blocks><block name=\"p\" type=\"Lookup2D\" file=\"grid.csv\"/></blocks>\n"
                 "  <connections>\n"
                 "    <connect from=\"u\" to=\"p.u1\"/><connect from=\"u\" to=\"p.u2\"/>\n"
                 "    <connect from=\"p.y\" to=\"y\"/>\n"
                 "  </connections>\n"
                 "</model>\n");
    files_.Write("project/d.xml",
                 "<diagram name=\"files\">\n"
                 "  <simulation stop=\"1\" step=\"0.01\" solver=\"rk4\" output-step=\"0.25\"/>\n"
                 "  <blocks>\n"
                 "    <block name=\"s\" type=\"FromFile\" file=\"series.csv\"/>\n"
                 "    <block name=\"l\" type=\"Lookup1D\" file=\"./table.csv\"/>\n"
                 "    <block name=\"half\" type=\"Gain\" k=\"0.5\"/>\n"
                 "    <block name=\"m\" type=\"model\" src=\"models/product.xml\"/>\n"
                 "    <block name=\"c\" type=\"Compare\" relation=\"lt\" constant=\"1\"/>\n"
                 "  </blocks>\n"
                 "  <connections>\n"
                 "    <connect from=\"s.y\" to=\"l.u\"/><connect from=\"s.y\" to=\"half.u\"/>\n"
                 "    <connect from=\"half.y\" to=\"m.u\"/><connect from=\"s.y\" to=\"c.u\"/>\n"
                 "  </connections>\n"
                 "  <log>\n"
                 "    <signal port=\"s.y\" as=\"s\"/><signal port=\"l.y\" as=\"l\"/>\n"
                 "    <signal port=\"m.y\" as=\"m\"/><signal port=\"c.y\" as=\"below\"/>\n"
                 "  </log>\n"
                 "</diagram>\n");
  }

  // At t = 0.25 and 0.75: s = 0.5 and 1.5, l = 5 s, m = (s / 2)^2, below = (s < 1).
  static void ExpectTheValues(const SignalLog& log) {
    EXPECT_DOUBLE_EQ(At(log, 0.25, "s"), 0.5);
    EXPECT_DOUBLE_EQ(At(log, 0.25, "l"), 2.5);
    EXPECT_DOUBLE_EQ(At(log, 0.25, "m"), 0.0625);
    EXPECT_EQ(At(log, 0.25, "below"), 1);
    EXPECT_DOUBLE_EQ(At(log, 0.75, "l"), 7.5);
    EXPECT_DOUBLE_EQ(At(log, 0.75, "m"), 0.5625);
    EXPECT_EQ(At(log, 0.75, "below"), 0);
  }

  test_support::ScratchDir files_;
};

TEST_F(DiagramFiles, CsvPathsAreRelativeToTheFileThatNamesThem) {
  // The diagram named relative to the working directory, and absolutely from elsewhere.
  ExpectTheValues(RunFrom(files_.path(), "project/d.xml"));
  ExpectTheValues(RunFrom("/", files_.path() + "/project/d.xml"));
  ExpectTheValues(RunFrom(files_.path() + "/project/models", "../d.xml"));
}

TEST_F(DiagramFiles, AMissingCsvFileIsNamedAsTheDiagramsFolderHasIt) {
  const std::string path = files_.Write("elsewhere/d.xml",
                                        "<diagram name=\"missing\">\n  <blocks>\n"
                                        "    <block name=\"s\" type=\"FromFile\" file=\"s.csv\"/>\n"
                                        "  </blocks>\n</diagram>\n");
  EXPECT_TRUE(test_support::FailsAt([&] { LoadDiagram(path, StandardBlocks()); }, path + ":3:5",
                                    {"block 's'", "parameter 'file' of FromFile",
                                     "cannot be opened: '" + files_.path() + "/elsewhere/s.csv'"}));
}

TEST_F(DiagramFiles, ATimeOutOfOrderIsNamedAtTheBlockAndTheCsvLine) {
  files_.Write("project/late.csv", "t, s\n0, 0\n2, 1\n1, 2\n");
  const std::string path = files_.Write(
      "project/late.xml",
      "<diagram name=\"late\">\n  <blocks>\n"
      "    <block name=\"s\" type=\"FromFile\" file=\"late.csv\"/>\n  </blocks>\n</diagram>\n");
  EXPECT_TRUE(test_support::FailsAt(
      [&] { LoadDiagram(path, StandardBlocks()); }, path + ":3:5",
      {"block 's'", files_.path() + "/project/late.csv:4: column 1: 1 must be above 2 (line 3)"}));
}

}  // namespace
}  // namespace blocksim
