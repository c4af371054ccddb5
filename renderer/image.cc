#include "renderer/image.h"

#include <png.h>

#include <cerrno>
#include <cstring>

#include "core/base/errors.h"

namespace blocksim::renderer {

void WritePng(Image image, const std::string& path) {
  // Each pixel's red, green and blue move from bytes 4 i.. down to 3 i..: never onto a byte not
  // read yet.
  std::vector<std::uint8_t>& rgb = image.rgba;
  const std::size_t pixels = rgb.size() / 4;
  for (std::size_t i = 0; i < pixels; ++i) {
    for (std::size_t channel = 0; channel < 3; ++channel) {
      rgb[3 * i + channel] = rgb[4 * i + channel];
    }
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  // libpng's simplified writer adds no time stamp, so equal images give equal files.
  errno = 0;
  if (!png_image_write_to_file(&png, path.c_str(), 0, rgb.data(), 0, nullptr)) {
    // libpng says "Write Error" for a failed fwrite; the system's reason is still in errno.
    const int error_number = errno;
    std::string message = png.message;
    if (error_number != 0 && message.find(std::strerror(error_number)) == std::string::npos) {
      message += std::string(": ") + std::strerror(error_number);
    }
    png_image_free(&png);
    throw Error({path}, "cannot write PNG: " + message);
  }
}

}  // namespace blocksim::renderer
