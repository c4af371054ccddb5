#include "apps/validate_command.h"

#include <exception>

#include "apps/error_report.h"
#include "apps/prepared_diagram.h"

namespace blocksim {

int ValidateCommand(const ValidateOptions& options, const BlockRegistry& registry,
                    std::ostream& out, std::ostream& err) {
  int status = 0;
  for (const std::string& file : options.files) {
    try {
      PreparedDiagram prepared(file, registry, {});
      out << file << ": ok\n";
    } catch (const std::exception& error) {
      err << ErrorReport(error, file) << '\n';
      status = 1;
    }
  }
  return status;
}

}  // namespace blocksim
