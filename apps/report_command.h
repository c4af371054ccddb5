#pragma once
// `blocksim report VALUES.json [-o DIR]`: writes DIR/report.md, the paper's reported numbers
// beside those of the runs already in DIR (see paper_report.h).

#include <ostream>
#include <string>

namespace blocksim {

struct ReportOptions {
  std::string values;
  std::string output_dir = "out";
};

// Returns 0, or 1 after printing the error to `err`.
int ReportCommand(const ReportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace blocksim
