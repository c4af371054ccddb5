#include "core/base/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// A name beside the target, unique to this process, so that concurrent writers do not collide.
std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp" + std::to_string(::getpid());
}

void Commit(const std::string& temp_path, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(temp_path, path, error);
  if (error) {
    std::filesystem::remove(temp_path, error);
    throw Error({path}, "cannot write file: " + error.message());
  }
}

}  // namespace

void WriteFileAtomicallyVia(const std::string& path,
                            const std::function<void(const std::string& temp_path)>& write) {
  const std::string temp_path = TemporaryPathFor(path);
  try {
    write(temp_path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp_path, ignored);
    throw;
  }
  Commit(temp_path, path);
}

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  WriteFileAtomicallyVia(path, [&](const std::string& temp_path) {
    std::ofstream out(temp_path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error({path}, "cannot open file for writing");
    write(out);
    out.flush();
    if (!out) throw Error({path}, "writing the file failed");
  });
}

}  // namespace blocksim
