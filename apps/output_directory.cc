#include "apps/output_directory.h"

#include "core/base/errors.h"

namespace blocksim {

void CreateOutputDirectory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error({dir.string()}, "cannot create the output directory: " + error.message());
}

}  // namespace blocksim
