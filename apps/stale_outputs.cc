#include "apps/stale_outputs.h"

#include <algorithm>

#include "apps/folder_lock.h"

namespace blocksim {

std::vector<std::string> FilesNotRewritten(const std::filesystem::path& dir,
                                           const std::set<std::string>& written) {
  std::vector<std::string> stale;
  std::error_code error;
  for (auto entry = std::filesystem::recursive_directory_iterator(dir, error);
       !error && entry != std::filesystem::recursive_directory_iterator(); entry.increment(error)) {
    if (entry->is_directory()) continue;
    const std::string name = std::filesystem::relative(entry->path(), dir).string();
    if (written.count(name) == 0 && name != FolderLock::kFileName) stale.push_back(name);
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

}  // namespace blocksim
