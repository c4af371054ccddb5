#pragma once
// Recorded signals: one row per logged time, one column per logged scalar, in memory; written as
// CSV with a header of names and every value at full double precision.

#include <string>
#include <vector>

namespace blocksim {

class SignalLog {
 public:
  explicit SignalLog(std::vector<std::string> names) : names_(std::move(names)) {}

  // Capacity for `rows` rows, so that recording allocates nothing until it is reached.
  void Reserve(size_t rows);
  // No rows; the reserved memory stays, for the next run.
  void Clear();
  // `values` holds one value per column.
  void Append(double time, const double* values);

  const std::vector<std::string>& names() const { return names_; }
  size_t rows() const { return times_.size(); }
  size_t columns() const { return names_.size(); }
  const std::vector<double>& times() const { return times_; }
  double value(size_t row, size_t column) const { return values_[row * names_.size() + column]; }
  // A copy of one column; -1 when there is no column of that name.
  int FindColumn(const std::string& name) const;
  std::vector<double> Column(size_t column) const;

  // Writes "time,<names>" then the rows, through a temporary file renamed into place.
  void WriteCsv(const std::string& path) const;
  // The same under another header: `header` names the time column, then every column.
  void WriteCsv(const std::string& path, const std::vector<std::string>& header) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> times_;
  std::vector<double> values_;
};

}  // namespace blocksim
