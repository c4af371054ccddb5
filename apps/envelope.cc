#include "apps/envelope.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "apps/sweep_statistics.h"
#include "core/base/errors.h"

namespace blocksim {

Envelope SignalEnvelope(const std::vector<const SignalLog*>& logs, const std::string& signal) {
  std::vector<std::pair<const SignalLog*, size_t>> columns;
  for (const SignalLog* log : logs) {
    const int column = log->FindColumn(signal);
    if (column >= 0) columns.emplace_back(log, static_cast<size_t>(column));
  }
  if (columns.empty()) throw Error({}, "no run kept the signal '" + signal + "'");
  size_t rows = columns.front().first->rows();
  for (const auto& [log, column] : columns) rows = std::min(rows, log->rows());

  Envelope envelope;
  envelope.runs = static_cast<int>(columns.size());
  const std::vector<double>& times = columns.front().first->times();
  envelope.time.assign(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(rows));
  std::vector<double> row_values(columns.size());
  for (size_t row = 0; row < rows; ++row) {
    for (size_t run = 0; run < columns.size(); ++run) {
      row_values[run] = columns[run].first->value(row, columns[run].second);
    }
    const Statistics statistics = Describe(row_values);
    envelope.min.push_back(statistics.min);
    envelope.max.push_back(statistics.max);
    envelope.mean.push_back(statistics.mean);
    envelope.std.push_back(statistics.std);
  }
  return envelope;
}

}  // namespace blocksim
