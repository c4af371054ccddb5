#include "apps/csv_reader.h"

#include <fstream>
#include <string_view>

#include "core/base/errors.h"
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

}  // namespace

int CsvTable::FindColumn(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path}, "cannot open file");
  auto fail = [&](size_t line, size_t column, const std::string& message) {
    throw Error({path + ":" + std::to_string(line) + ":" + std::to_string(column)}, message);
  };

  CsvTable table;
  std::string line;
  size_t line_number = 0;
  bool blank_seen = false;  // blank lines are allowed only at the end of the file
  size_t blank_line = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) {
      if (table.names.empty()) fail(line_number, 1, "expected the header line of column names");
      if (!blank_seen) blank_line = line_number;
      blank_seen = true;
      continue;
    }
    if (blank_seen) fail(blank_line, 1, "blank line inside the data");
    const std::vector<Field> fields = SplitFields(line);
    if (table.names.empty()) {
      for (const Field& field : fields) {
        const std::string name(Trim(field.text));
        if (name.empty()) fail(line_number, field.column, "empty column name in the header");
        if (table.FindColumn(name) >= 0) {
          fail(line_number, field.column, "column '" + name + "' appears twice in the header");
        }
        table.names.push_back(name);
      }
      table.columns.resize(table.names.size());
      continue;
    }
    if (fields.size() != table.names.size()) {
      fail(line_number,
           fields.size() < table.names.size() ? line.size() + 1 : fields[table.names.size()].column,
           "expected " + std::to_string(table.names.size()) + " values, found " +
               std::to_string(fields.size()));
    }
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::optional<double> value = ParseNumber(fields[i].text);
      if (!value) {
        fail(line_number, fields[i].column,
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
