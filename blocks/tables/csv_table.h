#pragma once
// A CSV file of numbers, as the tables and FromFile read it: one row per line, values separated
// by commas, every row as long as the first. Blank lines and lines starting with '#' are
// skipped, and a first line that is not all numbers is a header. A relative path is taken from
// the working directory.

#include <string>
#include <vector>

namespace blocksim {

// The rows of `path`. A file that cannot be opened, a value that is not a finite number, a row
// of another length or a file without rows is reported with FailParameter for parameter `name`
// of block `type`, naming the file and the line ("data.csv:4: column 2: 'x' is not a number").
std::vector<std::vector<double>> ReadCsvRows(const std::string& type, const std::string& name,
                                             const std::string& path);

}  // namespace blocksim
