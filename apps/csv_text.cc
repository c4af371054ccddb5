#include "apps/csv_text.h"

#include "core/base/errors.h"

namespace blocksim {
namespace {

// A place in the text being read, with the line and column that errors name.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  bool done() const { return i_ == text_.size(); }
  std::size_t line() const { return line_; }
  std::size_t column() const { return i_ - line_start_ + 1; }

  // The next field, unquoted; stops at the comma or line break after it.
  std::string Field() {
    std::string field;
    if (done() || text_[i_] != '"') {
      while (!AtFieldEnd()) {
        if (text_[i_] == '"') Fail("a quote inside an unquoted field");
        field += text_[i_++];
      }
      return field;
    }
    const Cursor open = *this;
    ++i_;
    while (true) {
      if (done()) open.Fail("this quoted field is never closed");
      if (text_.substr(i_, 2) == "\"\"") {
        field += '"';
        i_ += 2;
      } else if (text_[i_] == '"') {
        ++i_;
        break;
      } else {
        Advance(field);
      }
    }
    if (!AtFieldEnd()) Fail("expected a comma or the end of the line after a closing quote");
    return field;
  }

  // Steps over what ends a field: true after a comma (another field follows), false after a
  // line break or at the end of the text (the record is complete).
  bool NextField() {
    if (done()) return false;
    if (text_[i_] == ',') {
      ++i_;
      return true;
    }
    if (text_[i_] == '\r') ++i_;
    std::string line_break;
    Advance(line_break);
    return false;
  }

 private:
  bool AtFieldEnd() const {
    return done() || text_[i_] == ',' || text_[i_] == '\n' || text_.substr(i_, 2) == "\r\n";
  }

  // Moves one character into `field`, counting lines.
  void Advance(std::string& field) {
    if (text_[i_] == '\n') {
      ++line_;
      line_start_ = i_ + 1;
    }
    field += text_[i_++];
  }

  [[noreturn]] void Fail(const std::string& message) const {
    throw Error({path_ + ":" + std::to_string(line_) + ":" + std::to_string(column())}, message);
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t line_start_ = 0;
};

}  // namespace

std::string QuoteCsvField(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::vector<CsvRecord> ParseCsvRecords(std::string_view text, const std::string& path) {
  Cursor cursor(text, path);
  std::vector<CsvRecord> records;
  while (!cursor.done()) {
    CsvRecord record{cursor.line(), {}, {}};
    do {
      record.columns.push_back(cursor.column());
      record.fields.push_back(cursor.Field());
    } while (cursor.NextField());
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace blocksim
