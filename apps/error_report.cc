#include "apps/error_report.h"

#include "core/base/errors.h"

namespace blocksim {

std::string ErrorReport(const std::exception& error, const std::string& file) {
  if (const auto* located = dynamic_cast<const Error*>(&error)) {
    if (!located->origin().where.empty()) return located->what();
    return file + ": " + located->what();
  }
  return file + ": error: " + error.what();
}

}  // namespace blocksim
