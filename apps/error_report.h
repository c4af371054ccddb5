#pragma once
// One line per error for the terminal, always naming where it comes from.

#include <exception>
#include <string>

namespace blocksim {

// The error's own "origin: error: message" when it has an origin, else prefixed with `file`
// (the diagram or CSV being processed), so that every line names a file.
std::string ErrorReport(const std::exception& error, const std::string& file);

}  // namespace blocksim
