#pragma once
// One run at a time per output folder: two runs writing into one folder would mix their files
// (one run's signals.csv beside the other's metrics.json). The lock is an flock on a lock file in
// the folder, which the kernel releases when the process ends however it ends; a second run does
// not wait but fails at once with a message that says why.
//
// The lock file is removed when the lock is released, so that a finished run leaves only its
// results. Removing a lock file races with a run that opened it just before: that run would lock
// the removed file. Acquire therefore checks, once it holds the lock, that the file it locked is
// still the one at the name, and starts over if not.

#include <filesystem>

namespace blocksim {

class FolderLock {
 public:
  // The lock file's name inside a locked folder.
  static constexpr char kFileName[] = ".blocksim-run.lock";

  // Locks `dir` (which must exist). Throws Error naming `dir` when another process holds it or
  // the lock file cannot be created.
  explicit FolderLock(const std::filesystem::path& dir);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace blocksim
