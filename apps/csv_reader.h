#pragma once
// A strict reader for numeric CSV files such as a run's signals.csv: one header line of unique,
// non-empty column names, then rows of exactly as many numbers, separated by commas. Anything
// else is an Error that names the file, line and column.

#include <string>
#include <vector>

namespace blocksim {

struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i] holds the values under names[i]

  size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // The index of the named column, or -1.
  int FindColumn(const std::string& name) const;
};

CsvTable ReadCsv(const std::string& path);

}  // namespace blocksim
