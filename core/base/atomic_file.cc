#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ext/stdio_filebuf.h>
#include <filesystem>
#include <system_error>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// More names than concurrent writers of one file can plausibly hold.
constexpr int kAttempts = 100;

struct Temporary {
  std::string path;
  int fd = -1;
};

std::string Reason(int error_number) { return std::strerror(error_number); }

Temporary CreateTemporary(const std::string& path) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Temporary temporary{TemporaryPath(path, attempt)};
    temporary.fd =
        ::open(temporary.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (temporary.fd >= 0) return temporary;
    if (errno != EEXIST) {
      throw Error({path}, "cannot create a temporary file beside it: " + Reason(errno));
    }
  }
  throw Error({path}, "cannot create a temporary file beside it: " + TemporaryPath(path, 0) +
                          " and the next " + std::to_string(kAttempts - 1) + " names exist");
}

// Removes only the file this call created.
void Discard(const Temporary& temporary) {
  std::error_code ignored;
  std::filesystem::remove(temporary.path, ignored);
}

void Commit(const Temporary& temporary, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(temporary.path, path, error);
  if (error) {
    Discard(temporary);
    throw Error({path}, "cannot write file: " + error.message());
  }
}

}  // namespace

std::string TemporaryPath(const std::string& path, int attempt) {
  return path + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(attempt);
}

void WriteFileAtomicallyVia(const std::string& path,
                            const std::function<void(const std::string& temp_path)>& write) {
  Temporary temporary = CreateTemporary(path);
  ::close(temporary.fd);
  try {
    write(temporary.path);
  } catch (const Error& error) {
    Discard(temporary);
    if (error.origin().where == temporary.path) throw Error({path}, error.message());
    throw;
  } catch (...) {
    Discard(temporary);
    throw;
  }
  Commit(temporary, path);
}

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const Temporary temporary = CreateTemporary(path);
  try {
    // The stream writes to the descriptor that was created exclusively, never to a name.
    __gnu_cxx::stdio_filebuf<char> buffer(temporary.fd, std::ios::out | std::ios::binary);
    std::ostream out(&buffer);
    write(out);
    out.flush();
    if (!out) throw Error({path}, "writing the file failed: " + Reason(errno));
    if (buffer.close() == nullptr) {
      throw Error({path}, "writing the file failed: " + Reason(errno));
    }
  } catch (...) {
    Discard(temporary);
    throw;
  }
  Commit(temporary, path);
}

}  // namespace blocksim
