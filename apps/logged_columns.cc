#include "apps/logged_columns.h"

#include <map>
#include <string_view>

#include "core/base/errors.h"

namespace blocksim {

std::vector<LoggedColumn> LoggedColumns(const LoadedDiagram& loaded, const CompiledModel& model,
                                        const SignalLog& log) {
  std::vector<LoggedColumn> columns;
  for (size_t i = 0; i < loaded.logs.size(); ++i) {
    const LogRequest& request = loaded.logs[i];
    const SignalSlot slot = model.FindSignal(request.port, request.element);
    // The simulator logs one column for an element or a scalar, else one per element.
    const int width = request.element >= 0 ? 1 : slot.width;
    for (int k = 0; k < width; ++k) {
      columns.push_back({log.names().at(columns.size()), slot.unit, i});
    }
  }
  return columns;
}

void CheckDistinctColumns(const std::vector<LoggedColumn>& columns, const LoadedDiagram& loaded) {
  std::map<std::string_view, size_t> first_log;  // column name -> the <signal> that logs it
  for (const LoggedColumn& column : columns) {
    const auto [earlier, inserted] = first_log.emplace(column.name, column.log);
    if (inserted) continue;
    throw Error(loaded.log_origins.at(column.log),
                "signal column '" + column.name + "' is also a column of the signal '" +
                    loaded.logs[earlier->second].name + "' logged at " +
                    loaded.log_origins.at(earlier->second).where +
                    " (a vector signal x is logged as x[0], x[1], ...)");
  }
}

std::vector<std::string> HeaderWithUnits(const std::vector<LoggedColumn>& columns) {
  std::vector<std::string> header = {"time [s]"};
  for (const LoggedColumn& column : columns) {
    header.push_back(column.unit.empty() ? column.name : column.name + " [" + column.unit + "]");
  }
  return header;
}

}  // namespace blocksim
