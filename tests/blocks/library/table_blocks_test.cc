// Lookup1D and Lookup2D at, between and beyond their breakpoints, inline and from CSV files,
// and the CSV reader's errors with the file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "blocks/math/integrator.h"
#include "blocks/sources/clock.h"
#include "blocks/tables/lookup_1d.h"
#include "blocks/tables/lookup_2d.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/blocks/library/run_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

class TableRun : public SolverTest {};

// x = 0, 1, 3 and y = 0, 2, 1: slopes 2 and -0.5.
const Lookup1DSettings kTable = {.breakpoints = {0, 1, 3}, .table = {0, 2, 1}};

double Look(const Lookup1DSettings& settings, double u) {
  const Lookup1D lookup(settings);
  return BlockHarness(lookup).SetInput(0, u).SetModesFromZeroCrossings().OutputValue(0);
}

TEST(Lookup1D, LinearAtAndBetweenBreakpoints) {
  EXPECT_EQ(Look(kTable, 0), 0);
  EXPECT_EQ(Look(kTable, 1), 2);
  EXPECT_EQ(Look(kTable, 3), 1);
  EXPECT_EQ(Look(kTable, 0.25), 0.5);
  EXPECT_EQ(Look(kTable, 2), 1.5);  // 2 - 0.5 * 1
}

TEST(Lookup1D, BeyondTheEndsClipsOrExtrapolates) {
  EXPECT_EQ(Look(kTable, -1), 0);
  EXPECT_EQ(Look(kTable, 7), 1);
  Lookup1DSettings extrapolate = kTable;
  extrapolate.beyond = "extrapolate";
  EXPECT_EQ(Look(extrapolate, -1), -2);  // slope 2 continued
  EXPECT_EQ(Look(extrapolate, 5), 0);    // 1 - 0.5 * 2
}

TEST(Lookup1D, HoldKeepsTheValueOfTheBreakpointBelow) {
  Lookup1DSettings hold = kTable;
  hold.method = "hold";
  EXPECT_EQ(Lookup1D(hold).num_zero_crossings(), 2);  // the jumps at x = 1 and x = 3
  EXPECT_EQ(Look(hold, -1), 0);
  EXPECT_EQ(Look(hold, 0.99), 0);
  EXPECT_EQ(Look(hold, 1), 2);
  EXPECT_EQ(Look(hold, 2.5), 2);
  EXPECT_EQ(Look(hold, 3), 1);
  EXPECT_EQ(Look(hold, 10), 1);
}

TEST_P(TableRun, HeldTableOfTheTimeIntegratesExactly) {
  // u = t through the held table: y = 0 on [0, 1), 2 on [1, 3), 1 from 3; at t = 3.5 the
  // integral is 2 * 2 + 0.5 = 4.5, exact once steps end on the located jumps.
  Lookup1DSettings hold = kTable;
  hold.method = "hold";
  Diagram d("held");
  d.Add<Clock>("t", ClockSettings{});
  d.Add<Lookup1D>("f", hold);
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("t.y", "f.u");
  d.Connect("f.y", "x.u");
  const auto result = Run(std::move(d), 3.5, {{"x.y", -1, "x"}});
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 4.5, 1e-9);
  EXPECT_EQ(result.stats.events, 2);
}

TEST(Lookup2D, BilinearInsideClippedOrExtrapolatedOutside) {
  // T(r, c) = r + 10 c on rows 0, 1 and columns 0, 2: bilinear interpolation is exact for it.
  const Lookup2DSettings plane = {.rows = {0, 1}, .columns = {0, 2}, .table = {0, 20, 1, 21}};
  auto look = [](const Lookup2DSettings& s, double r, double c) {
    const Lookup2D lookup(s);
    return BlockHarness(lookup).SetInput("u1", r).SetInput("u2", c).OutputValue(0);
  };
  EXPECT_EQ(look(plane, 0, 0), 0);
  EXPECT_EQ(look(plane, 1, 2), 21);
  EXPECT_DOUBLE_EQ(look(plane, 0.5, 1), 10.5);
  EXPECT_DOUBLE_EQ(look(plane, 0.25, 0.5), 5.25);
  EXPECT_EQ(look(plane, 3, -1), 1);  // clipped to the corner (1, 0)
  Lookup2DSettings extrapolate = plane;
  extrapolate.beyond = "extrapolate";
  EXPECT_DOUBLE_EQ(look(extrapolate, 3, -1), -7);  // 3 + 10 * -1
  // A saddle, T = r c on a 2 x 2 grid, at the middle: (0 + 0 + 0 + 1) / 4.
  const Lookup2DSettings saddle = {.rows = {0, 1}, .columns = {0, 1}, .table = {0, 0, 0, 1}};
  EXPECT_DOUBLE_EQ(look(saddle, 0.5, 0.5), 0.25);
}

class CsvTables : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("blocksim_csv_" +
                      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(CsvTables, Lookup1DFromAFileWithAHeaderAndComments) {
  const std::string path = Write("t.csv", "x, y\n# slope 2 then -0.5\n0, 0\n1, 2\n\n3, 1\n");
  EXPECT_EQ(Look({.file = path}, 2), 1.5);
  EXPECT_EQ(Look({.file = path}, 0.25), 0.5);
}

TEST_F(CsvTables, Lookup2DFromAFile) {
  const std::string path = Write("t.csv", "0, 0, 2\n0, 0, 20\n1, 1, 21\n");
  const Lookup2D lookup(Lookup2DSettings{.file = path});
  EXPECT_DOUBLE_EQ(BlockHarness(lookup).SetInput("u1", 0.5).SetInput("u2", 1.0).OutputValue(0),
                   10.5);
}

TEST_F(CsvTables, BadFilesAreNamedWithTheirLine) {
  const std::string bad_value = Write("v.csv", "x,y\n0,0\n1,abc\n");
  ExpectParameterError([&] { Lookup1D({.file = bad_value}); }, "file",
                       bad_value + ":3: column 2: 'abc' is not a finite number");
  const std::string short_row = Write("r.csv", "0,0\n1\n");
  ExpectParameterError([&] { Lookup1D({.file = short_row}); }, "file",
                       short_row + ":2: 1 values, but the first row has 2");
  // Breakpoints out of order: named at the file's line and column, with the line before.
  const std::string unordered = Write("o.csv", "x,y\n0,0\n2,1\n\n1,3\n");
  ExpectParameterError([&] { Lookup1D({.file = unordered}); }, "file",
                       unordered +
                           ":5: column 1: 1 must be above 2 (line 3): the breakpoints "
                           "must increase strictly");
  const std::string rows = Write("r2.csv", "0, 0, 2\n1, 0, 20\n1, 1, 21\n");
  ExpectParameterError([&] { Lookup2D({.file = rows}); }, "file",
                       rows + ":3: column 1: 1 must be above 1 (line 2)");
  const std::string columns = Write("c2.csv", "0, 2, 2\n0, 0, 20\n1, 1, 21\n");
  ExpectParameterError([&] { Lookup2D({.file = columns}); }, "file",
                       columns + ":1: column 3: 2 must be above 2 (column 2)");
  ExpectParameterError([&] { Lookup1D({.file = "/nonexistent/t.csv"}); }, "file",
                       "cannot be opened: '/nonexistent/t.csv'");
  const std::string empty = Write("e.csv", "# nothing\n");
  ExpectParameterError([&] { Lookup1D({.file = empty}); }, "file", "without rows of numbers");
}

TEST(TableBlocks, RejectBadInlineTables) {
  ExpectParameterError(
      [] {
        Lookup1D({.breakpoints = {0, 0}, .table = {1, 2}});
      },
      "breakpoints", "must increase strictly, got 0 then 0");
  ExpectParameterError([] { Lookup1D({.breakpoints = {0}, .table = {1}}); }, "breakpoints",
                       "at least 2 breakpoints");
  ExpectParameterError(
      [] {
        Lookup1D({.breakpoints = {0, 1}, .table = {1}});
      },
      "table", "needs 2 values (one per breakpoint), got 1");
  ExpectParameterError([] { Lookup1D({.method = "cubic"}); }, "method", "must be one of");
  ExpectParameterError(
      [] {
        Lookup2D({.table = {1, 2, 3}});
      },
      "table", "needs 4 values (len(rows) * len(columns)), got 3");
  ExpectParameterError([] { Lookup2D({.columns = {1, 0}}); }, "columns", "must increase");
  ExpectParameterError([] { Lookup2D({.beyond = "wrap"}); }, "beyond", "must be one of");
}

INSTANTIATE_TEST_SUITE_P(Solvers, TableRun, ::testing::Values("rk4", "dopri5"));

}  // namespace
}  // namespace blocksim
