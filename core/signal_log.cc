#include "core/signal_log.h"

#include <charconv>

#include "core/base/atomic_file.h"

namespace blocksim {

void SignalLog::Reserve(size_t rows) {
  times_.reserve(rows);
  values_.reserve(rows * names_.size());
}

void SignalLog::Clear() {
  times_.clear();
  values_.clear();
}

void SignalLog::Append(double time, const double* values) {
  times_.push_back(time);
  values_.insert(values_.end(), values, values + names_.size());
}

int SignalLog::FindColumn(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> SignalLog::Column(size_t column) const {
  std::vector<double> values(rows());
  for (size_t row = 0; row < rows(); ++row) values[row] = value(row, column);
  return values;
}

void SignalLog::WriteCsv(const std::string& path) const {
  std::vector<std::string> header = {"time"};
  header.insert(header.end(), names_.begin(), names_.end());
  WriteCsv(path, header);
}

void SignalLog::WriteCsv(const std::string& path, const std::vector<std::string>& header) const {
  WriteFileAtomically(path, [&](std::ostream& out) {
    for (size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
    out << '\n';
    // Shortest round-trip text: full precision, and independent of the locale.
    char buffer[32];
    auto write_number = [&](double value) {
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
      out.write(buffer, result.ptr - buffer);
    };
    for (size_t row = 0; row < rows(); ++row) {
      write_number(times_[row]);
      for (size_t column = 0; column < names_.size(); ++column) {
        out << ',';
        write_number(value(row, column));
      }
      out << '\n';
    }
  });
}

}  // namespace blocksim
