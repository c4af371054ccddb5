#include "apps/csv_reader.h"

#include <algorithm>
#include <fstream>
#include <string_view>
#include <utility>

#include "apps/csv_text.h"
#include "core/base/errors.h"
#include "core/base/input_file.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

// One field of a line and the column (1-based, in characters) where it starts.
struct Field {
  std::string_view text;
  size_t column;
};

std::vector<Field> SplitFields(std::string_view line) {
  std::vector<Field> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.push_back({line.substr(start, end - start), start + 1});
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string_view Trim(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

[[noreturn]] void Fail(const std::string& path, size_t line, size_t column,
                       const std::string& message) {
  throw Error({path + ":" + std::to_string(line) + ":" + std::to_string(column)}, message);
}

// "y [rad/s]" -> {"y", "rad/s"}; a name without a bracketed end has no unit.
std::pair<std::string, std::string> SplitUnit(std::string_view text) {
  const size_t open = text.rfind(" [");
  if (open == std::string_view::npos || !text.ends_with(']')) return {std::string(text), ""};
  return {std::string(Trim(text.substr(0, open))),
          std::string(text.substr(open + 2, text.size() - open - 3))};
}

void ReadHeader(const CsvRecord& header, const std::string& path, size_t line_number,
                CsvTable& table) {
  for (size_t i = 0; i < header.fields.size(); ++i) {
    auto [name, unit] = SplitUnit(Trim(header.fields[i]));
    if (name.empty()) Fail(path, line_number, header.columns[i], "empty column name in the header");
    if (std::find(table.names.begin(), table.names.end(), name) != table.names.end()) {
      Fail(path, line_number, header.columns[i],
           "column '" + name + "' appears twice in the header");
    }
    table.names.push_back(std::move(name));
    table.units.push_back(std::move(unit));
  }
  table.columns.resize(table.names.size());
}

}  // namespace

int CsvTable::FindColumn(const std::string& name) const {
  const std::string_view wanted = Trim(name);
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == wanted || Label(i) == wanted) return static_cast<int>(i);
  }
  return -1;
}

std::string CsvTable::Label(size_t i) const {
  return units[i].empty() ? names[i] : names[i] + " [" + units[i] + "]";
}

CsvTable ReadCsv(const std::string& path) {
  RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path}, "cannot open file");

  CsvTable table;
  std::string line;
  size_t line_number = 0;
  bool blank_seen = false;  // blank lines are allowed only at the end of the file
  size_t blank_line = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) {
      if (table.names.empty())
        Fail(path, line_number, 1, "expected the header line of column names");
      if (!blank_seen) blank_line = line_number;
      blank_seen = true;
      continue;
    }
    if (blank_seen) Fail(path, blank_line, 1, "blank line inside the data");
    if (table.names.empty()) {
      ReadHeader(ParseCsvRecords(line, path).front(), path, line_number, table);
      continue;
    }
    const std::vector<Field> fields = SplitFields(line);
    if (fields.size() != table.names.size()) {
      Fail(path, line_number,
           fields.size() < table.names.size() ? line.size() + 1 : fields[table.names.size()].column,
           "expected " + std::to_string(table.names.size()) + " values, found " +
               std::to_string(fields.size()));
    }
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::optional<double> value = ParseNumber(fields[i].text);
      if (!value) {
        Fail(path, line_number, fields[i].column,
             "'" + std::string(Trim(fields[i].text)) + "' is not a number (column '" +
                 table.names[i] + "')");
      }
      table.columns[i].push_back(*value);
    }
  }
  if (in.bad()) throw Error({path}, "reading the file failed");
  if (table.names.empty()) throw Error({path}, "the file is empty (expected a header line)");
  return table;
}

}  // namespace blocksim
