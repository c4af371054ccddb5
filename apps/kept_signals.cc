#include "apps/kept_signals.h"

#include <algorithm>

#include "apps/csv_reader.h"
#include "core/base/join_names.h"

namespace blocksim {

void CheckKeptSignals(const Keep& keep, const std::vector<std::string>& logged,
                      const Origin& origin) {
  for (const std::string& name : keep.signals) {
    if (std::find(logged.begin(), logged.end(), name) == logged.end()) {
      throw Error(origin, "<keep> signal '" + name + "' is not logged by the diagram (it logs: " +
                              JoinNames(logged) + ")");
    }
  }
}

SignalLog KeptSignals(const SignalLog& log, const Keep& keep) {
  if (keep.signals.empty()) return SignalLog({});  // no rows of times without values
  CheckKeptSignals(keep, log.names(), {});  // a run compiled on its own may log other columns
  std::vector<int> columns;
  for (const std::string& name : keep.signals) columns.push_back(log.FindColumn(name));
  SignalLog kept(keep.signals);
  std::vector<double> row(columns.size());
  for (size_t r = 0; r < log.rows(); r += keep.decimate) {
    for (size_t i = 0; i < columns.size(); ++i) row[i] = log.value(r, columns[i]);
    kept.Append(log.times()[r], row.data());
  }
  return kept;
}

std::filesystem::path KeptSignalsPath(const std::filesystem::path& dir, int index) {
  return dir / "signals" / ("run-" + std::to_string(index) + ".csv");
}

SignalLog ReadKeptSignals(const std::string& path, const Keep& keep) {
  const CsvTable table = ReadCsv(path);
  std::vector<std::string> expected = {"time"};
  expected.insert(expected.end(), keep.signals.begin(), keep.signals.end());
  if (table.names != expected) {
    throw Error({path + ":1:1"}, "expected the columns " + JoinNames(expected) +
                                     " (the study's kept signals), found " +
                                     JoinNames(table.names));
  }
  SignalLog log(keep.signals);
  std::vector<double> row(keep.signals.size());
  for (size_t r = 0; r < table.rows(); ++r) {
    for (size_t i = 0; i < row.size(); ++i) row[i] = table.columns[i + 1][r];
    log.Append(table.columns[0][r], row.data());
  }
  return log;
}

}  // namespace blocksim
