#pragma once
// What a run that did not finish says about the files beside its own: an earlier run's figure
// next to this run's signals.csv would show a result that is not this one. Nothing is deleted
// (those files are not this run's to delete); metrics.json lists them as stale instead.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace blocksim {

// The files under `dir` (relative to it, sorted) other than `written` and the folder's lock file.
std::vector<std::string> FilesNotRewritten(const std::filesystem::path& dir,
                                           const std::set<std::string>& written);

}  // namespace blocksim
