#include "apps/report_command.h"

#include <exception>

#include "apps/error_report.h"
#include "apps/paper_report.h"
#include "core/base/atomic_file.h"

namespace blocksim {

int ReportCommand(const ReportOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const std::string report = PaperReport(options.values, options.output_dir);
    const std::string path = options.output_dir + "/report.md";
    WriteFileAtomically(path, [&](std::ostream& file) { file << report; });
    out << "report -> " << path << '\n';
    return 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.values) << '\n';
    return 1;
  }
}

}  // namespace blocksim
