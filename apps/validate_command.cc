#include "apps/validate_command.h"

#include <exception>
#include <set>

#include "apps/error_report.h"
#include "apps/figure_builder.h"
#include "apps/prepared_diagram.h"

namespace blocksim {

int ValidateCommand(const ValidateOptions& options, const BlockRegistry& registry,
                    std::ostream& out, std::ostream& err) {
  int status = 0;
  std::set<std::string> names;  // as `run` refuses two diagrams of one name
  LoadOptions load;
  load.limits = options.limits;
  for (const std::string& file : options.files) {
    try {
      PreparedDiagram prepared(file, registry, load);
      const SimulatorConfig& config = prepared.loaded().config;
      CheckFigureLayouts(prepared.loaded().figures, config.start, config.stop);
      CheckUniqueName(prepared.loaded(), names);
      out << file << ": ok\n";
    } catch (const std::exception& error) {
      err << ErrorReport(error, file) << '\n';
      status = 1;
    }
  }
  return status;
}

}  // namespace blocksim
