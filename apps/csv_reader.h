#pragma once
// A strict reader for numeric CSV files such as a run's signals.csv: one header line of unique,
// non-empty column names, then rows of exactly as many numbers, separated by commas. Anything
// else is an Error that names the file, line and column. Header names may be quoted as RFC 4180
// quotes them ("a, b"), and may end in a unit in brackets, as `run --csv-units` writes them:
// "y [rad/s]" is the column y in rad/s.

#include <string>
#include <vector>

namespace blocksim {

struct CsvTable {
  std::vector<std::string> names;            // without the units
  std::vector<std::string> units;            // units[i] of names[i]; empty when not given
  std::vector<std::vector<double>> columns;  // columns[i] holds the values under names[i]

  size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // The index of the column named `name` (blanks around it ignored), with or without its unit
  // ("y" or "y [rad/s]"), or -1.
  int FindColumn(const std::string& name) const;
  // "y [rad/s]", or "y" without a unit: a label for column `i`.
  std::string Label(size_t i) const;
};

CsvTable ReadCsv(const std::string& path);

}  // namespace blocksim
