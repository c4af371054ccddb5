#include "apps/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// Whether `fd` is still the file at `path` (not removed or replaced since it was opened).
bool IsAt(int fd, const std::filesystem::path& path) {
  struct stat opened {
  }, named{};
  return ::fstat(fd, &opened) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) : path_(dir / kFileName) {
  while (true) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      throw Error({dir.string()}, "cannot create the lock file " + std::string(kFileName) + ": " +
                                      std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      if (error == EWOULDBLOCK) {
        throw Error({dir.string()}, "another blocksim run is writing into this folder (it holds " +
                                        std::string(kFileName) +
                                        "); wait for it to end or choose another -o");
      }
      throw Error({dir.string()}, "cannot lock the folder: " + std::string(std::strerror(error)));
    }
    if (IsAt(fd_, path_)) return;
    ::close(fd_);  // the holder before us removed it: lock the one at the name now
  }
}

FolderLock::~FolderLock() {
  ::unlink(path_.c_str());  // while still holding the lock: see the header
  ::close(fd_);
}

}  // namespace blocksim
