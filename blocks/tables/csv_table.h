#pragma once
// A CSV file of numbers, as the tables and FromFile read it: one row per line, values separated
// by commas, every row as long as the first. Blank lines and lines starting with '#' are
// skipped, and a first line that is not all numbers is a header. The path is opened as given: a
// diagram's loader has already taken a relative one from the diagram's (or model's) folder
// (the blocks mark their file parameters with Path(), core/parameter_table.h).

#include <string>
#include <vector>

namespace blocksim {

// One row of numbers and the file's line it stands on (from 1).
struct CsvRow {
  int line;
  std::vector<double> values;
};

// The rows of `path`. A file that cannot be opened, a value that is not a finite number, a row
// of another length or a file without rows is reported with FailParameter for parameter `name`
// of block `type`, naming the file and the line ("data.csv:4: column 2: 'x' is not a number").
std::vector<CsvRow> ReadCsvRows(const std::string& type, const std::string& name,
                                const std::string& path);

// FailParameter for `name` of `type` unless the values in `column` (from 0) increase strictly
// down `rows`, naming the file's line and the column (from 1) where they do not.
void CheckColumnIncreases(const std::string& type, const std::string& name, const std::string& path,
                          const std::vector<CsvRow>& rows, int column);

// The same along `row`, from `column` (from 0) to its end.
void CheckRowIncreases(const std::string& type, const std::string& name, const std::string& path,
                       const CsvRow& row, int column);

}  // namespace blocksim
