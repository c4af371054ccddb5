#pragma once
// out/report.md: the paper's reported numbers beside ours. A values file (JSON) lists, section by
// section, each quantity the paper reports: which diagram's run it comes from, whether it is a
// performance index's final value ("index": block name) or an extreme of a logged signal
// ("signal", "stat": "min" | "max", optional window "from"/"to" in seconds), and the paper's
// value (a number, or text where the paper gives none). The report reads each diagram's
// metrics.json and signals.csv under the output directory.

#include <string>

namespace blocksim {

// Returns the Markdown report; throws Error naming the file and entry at fault.
std::string PaperReport(const std::string& values_path, const std::string& output_directory);

}  // namespace blocksim
