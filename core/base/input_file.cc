#include "core/base/input_file.h"

#include <filesystem>

#include "core/base/errors.h"

namespace blocksim {

void RequireRegularFile(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error) throw Error({path}, "cannot open '" + path + "': " + error.message());
  if (std::filesystem::is_directory(status)) {
    throw Error({path}, "'" + path + "' is a directory; expected a file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw Error({path}, "'" + path + "' is not a regular file (a device, FIFO or socket)");
  }
}

}  // namespace blocksim
