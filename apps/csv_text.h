#pragma once
// CSV with text fields (RFC 4180), for tables such as runs.csv whose error column holds any
// text: a field with a comma, a double quote or a line break is enclosed in double quotes, a
// quote inside doubled. csv_reader.h reads the numeric tables (signals.csv).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace blocksim {

// `text` in double quotes, each quote in it doubled: "a ""b"", c".
std::string QuoteCsvField(std::string_view text);

struct CsvRecord {
  std::size_t line = 0;  // the line it starts on, from 1
  std::vector<std::string> fields;
  std::vector<std::size_t> columns;  // where fields[i] starts (its quote, if quoted), from 1
};

// The records of `text`, unquoted. A record ends at a line break (LF or CRLF) outside quotes; a
// quoted field may hold anything. Throws Error at path:line:column for a quote that is never
// closed, text after a closing quote, or a quote inside an unquoted field. A final line break is
// optional.
std::vector<CsvRecord> ParseCsvRecords(std::string_view text, const std::string& path);

}  // namespace blocksim
