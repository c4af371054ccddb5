#include "apps/error_report.h"

#include <cstdio>

#include "core/base/errors.h"

namespace blocksim {
namespace {

std::string Located(const std::exception& error, const std::string& file) {
  if (const auto* located = dynamic_cast<const Error*>(&error)) {
    if (!located->origin().where.empty()) return located->what();
    return file + ": " + located->what();
  }
  return file + ": error: " + error.what();
}

}  // namespace

std::string ErrorReport(const std::exception& error, const std::string& file) {
  return PrintableText(Located(error, file));
}

std::string PrintableText(std::string_view text) {
  std::string printable;
  printable.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte >= 0x20 && byte != 0x7f) || c == '\n' || c == '\t') {
      printable += c;
    } else if (c == '\r') {
      printable += "\\r";
    } else {
      char escape[5];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      printable += escape;
    }
  }
  return printable;
}

}  // namespace blocksim
