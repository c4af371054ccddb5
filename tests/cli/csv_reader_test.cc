#include "apps/csv_reader.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"
#include "tests/support/scratch_dir.h"

namespace blocksim {
namespace {

class CsvReaderTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) { return dir_.Write("data.csv", text); }

  // The "file:line:column" an error names.
  std::string ErrorWhere(const std::string& text) {
    const std::string path = Write(text);
    try {
      ReadCsv(path);
    } catch (const Error& error) {
      const std::string& where = error.origin().where;
      EXPECT_EQ(where.rfind(path, 0), 0u) << where;
      return where.substr(path.size());
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }

  test_support::ScratchDir dir_;
};

TEST_F(CsvReaderTest, ReadsColumnsByName) {
  const CsvTable table = ReadCsv(Write("time,y\n0,1.5\n0.5,-2e-3\r\n1, 3\n"));
  ASSERT_EQ(table.names, (std::vector<std::string>{"time", "y"}));
  EXPECT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.columns[0], (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(table.columns[1], (std::vector<double>{1.5, -2e-3, 3}));
  EXPECT_EQ(table.FindColumn("y"), 1);
  EXPECT_EQ(table.FindColumn("z"), -1);
}

TEST_F(CsvReaderTest, HeaderOnlyHasNoRows) {
  const CsvTable table = ReadCsv(Write("time,y\n"));
  EXPECT_EQ(table.names.size(), 2u);
  EXPECT_EQ(table.rows(), 0u);
}

TEST_F(CsvReaderTest, TrailingBlankLinesAreAllowed) {
  EXPECT_EQ(ReadCsv(Write("a\n1\n\n\n")).rows(), 1u);
}

TEST_F(CsvReaderTest, ErrorsNameLineAndColumn) {
  // "0,x1" : the bad field starts at column 3 of line 3.
  EXPECT_EQ(ErrorWhere("time,y\n0,1\n0,x1\n"), ":3:3");
  EXPECT_EQ(ErrorWhere("time,y\n0,1,2\n"), ":2:5");    // the extra field
  EXPECT_EQ(ErrorWhere("time,y\n0\n"), ":2:2");        // just past the short line
  EXPECT_EQ(ErrorWhere("time,,y\n"), ":1:6");          // empty name
  EXPECT_EQ(ErrorWhere("time,y,time\n"), ":1:8");      // duplicate name
  EXPECT_EQ(ErrorWhere("time\n1\n\n2\n"), ":3:1");     // blank line inside the data
  EXPECT_EQ(ErrorWhere("\ntime\n1\n"), ":1:1");        // no header on the first line
  EXPECT_EQ(ErrorWhere("time,y\n0,1,\n"), ":2:5");     // a trailing comma is an empty field
  EXPECT_EQ(ErrorWhere("time,y\n0,1.5.2\n"), ":2:3");  // ParseNumber is strict
}

TEST_F(CsvReaderTest, MissingAndEmptyFilesAreErrors) {
  EXPECT_THROW(ReadCsv(dir_.path() + "/missing.csv"), Error);
  EXPECT_THROW(ReadCsv(Write("")), Error);
}

}  // namespace
}  // namespace blocksim
