#include "blocks/tables/csv_table.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/base/numbers.h"
#include "core/parameter_rule.h"

namespace blocksim {
namespace {

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// FailParameter unless `value` is after `previous`, which stands at `previous_at`.
void CheckAfter(const std::string& type, const std::string& name, const std::string& where,
                double previous, double value, const std::string& previous_at) {
  if (value > previous) return;
  FailParameter(type, name,
                "names a bad file: " + where + FormatNumber(value) + " must be above " +
                    FormatNumber(previous) + " (" + previous_at +
                    "): the breakpoints must increase strictly");
}

std::string Cell(const std::string& path, int line, int column) {
  return path + ":" + std::to_string(line) + ": column " + std::to_string(column + 1) + ": ";
}

}  // namespace

std::vector<CsvRow> ReadCsvRows(const std::string& type, const std::string& name,
                                const std::string& path) {
  std::ifstream file(path);
  if (!file) FailParameter(type, name, "names a file that cannot be opened: '" + path + "'");
  std::vector<CsvRow> rows;
  std::string line;
  bool first = true;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    const bool header_allowed = first;
    first = false;
    const std::vector<std::string> cells = SplitCells(text);
    std::vector<double> row;
    std::optional<size_t> bad;
    for (size_t c = 0; c < cells.size() && !bad; ++c) {
      const std::optional<double> value = ParseNumber(cells[c]);
      if (value && std::isfinite(*value)) {
        row.push_back(*value);
      } else {
        bad = c;
      }
    }
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (bad) {
      if (header_allowed) continue;
      FailParameter(type, name,
                    "names a bad file: " + where + "column " + std::to_string(*bad + 1) + ": '" +
                        cells[*bad] + "' is not a finite number");
    }
    if (!rows.empty() && row.size() != rows.front().values.size()) {
      FailParameter(type, name,
                    "names a bad file: " + where + std::to_string(row.size()) +
                        " values, but the first row has " +
                        std::to_string(rows.front().values.size()));
    }
    rows.push_back({number, std::move(row)});
  }
  if (rows.empty())
    FailParameter(type, name, "names a file without rows of numbers: '" + path + "'");
  return rows;
}

void CheckColumnIncreases(const std::string& type, const std::string& name, const std::string& path,
                          const std::vector<CsvRow>& rows, int column) {
  for (size_t r = 1; r < rows.size(); ++r) {
    CheckAfter(type, name, Cell(path, rows[r].line, column), rows[r - 1].values[column],
               rows[r].values[column], "line " + std::to_string(rows[r - 1].line));
  }
}

void CheckRowIncreases(const std::string& type, const std::string& name, const std::string& path,
                       const CsvRow& row, int column) {
  for (size_t c = column + 1; c < row.values.size(); ++c) {
    CheckAfter(type, name, Cell(path, row.line, static_cast<int>(c)), row.values[c - 1],
               row.values[c], "column " + std::to_string(c));
  }
}

}  // namespace blocksim
