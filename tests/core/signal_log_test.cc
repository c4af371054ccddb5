// The CSV: a header of names, every value back to the same double, and no partial file.

#include "core/signal_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/simulator.h"
#include "tests/core/decay_diagram.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

// A run reserves its log's rows before it starts, so that logging allocates nothing while it runs,
// but no more than about a million: 1e7 planned rows of a few signals would otherwise claim
// hundreds of megabytes before the first step, and a run may be refused or stopped long before.
TEST(SignalLog, ARunReservesItsRowsUpToAboutAMillion) {
  const CompiledModel model = CompiledModel::Compile(testing::Decay());
  SimulatorConfig config;
  config.step = 1e-3;
  config.output_step = 1e-3;
  config.stop = 1;  // 1001 rows
  EXPECT_GE(Simulator(model, config, {{"x.y", -1, "x"}}).log().times().capacity(), 1001u);
  config.stop = 1e4;  // 1e7 + 1 rows
  const size_t reserved = Simulator(model, config, {{"x.y", -1, "x"}}).log().times().capacity();
  EXPECT_GE(reserved, size_t{1} << 20);
  EXPECT_LT(reserved, size_t{2} << 20);
}

TEST(SignalLog, CsvHasHeaderAndRoundTripsEveryDouble) {
  const std::string path = ::testing::TempDir() + "/log.csv";
  SignalLog log({"omega", "u"});
  const double first[] = {0.1 + 0.2, -1e-300};
  const double second[] = {M_PI, 12.0};
  log.Append(0.0, first);
  log.Append(1.0 / 3.0, second);
  log.WriteCsv(path);
  std::istringstream text(test_support::ReadFile(path));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, "time,omega,u");
  std::vector<double> values;
  while (std::getline(text, line)) {
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) values.push_back(*ParseNumber(cell));
  }
  const std::vector<double> expected = {0.0, 0.1 + 0.2, -1e-300, 1.0 / 3.0, M_PI, 12.0};
  EXPECT_EQ(values, expected);  // exact: shortest round-trip formatting
}

TEST(AtomicFile, AFailedWriteLeavesNoFileBehind) {
  const std::string path = ::testing::TempDir() + "/partial.csv";
  std::filesystem::remove(path);
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "half a result";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir())) {
    EXPECT_EQ(entry.path().string().find("partial.csv.tmp"), std::string::npos);
  }
}

TEST(AtomicFile, AnExistingResultIsReplacedWhole) {
  const std::string path = ::testing::TempDir() + "/replaced.txt";
  WriteFileAtomically(path, [](std::ostream& out) { out << "old"; });
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "new but unfinished";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(test_support::ReadFile(path), "old");
  WriteFileAtomically(path, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(test_support::ReadFile(path), "new");
}

TEST(AtomicFile, AnUnwritableDirectoryIsAnErrorNamingThePath) {
  try {
    WriteFileAtomically("/nonexistent-dir/x.csv", [](std::ostream& out) { out << 1; });
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-dir/x.csv"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos);
  }
}

TEST(AtomicFile, WhatIsAtTheTemporaryNameIsNeitherWrittenThroughNorRemoved) {
  const std::string dir = ::testing::TempDir() + "/planted";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/result.csv";
  const std::string victim = dir + "/victim.txt";
  { std::ofstream(victim) << "precious"; }
  std::filesystem::create_symlink(victim, TemporaryPath(path, 0));
  { std::ofstream(TemporaryPath(path, 1)) << "someone else's"; }
  WriteFileAtomically(path, [](std::ostream& out) { out << "result"; });
  EXPECT_EQ(test_support::ReadFile(path), "result");
  EXPECT_EQ(test_support::ReadFile(victim), "precious");
  EXPECT_TRUE(std::filesystem::is_symlink(TemporaryPath(path, 0)));
  EXPECT_EQ(test_support::ReadFile(TemporaryPath(path, 1)), "someone else's");
  EXPECT_FALSE(std::filesystem::exists(TemporaryPath(path, 2)));  // used, then renamed
}

TEST(AtomicFile, AWritersErrorAboutTheTemporaryFileNamesTheResult) {
  const std::string path = ::testing::TempDir() + "/via.png";
  try {
    WriteFileAtomicallyVia(path, [](const std::string& temp_path) {
      throw Error({temp_path}, "cannot write PNG: No space left on device");
    });
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ": error: cannot write PNG: No space left on device");
  }
  EXPECT_FALSE(std::filesystem::exists(TemporaryPath(path, 0)));
}

}  // namespace
}  // namespace blocksim
