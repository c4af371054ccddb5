#pragma once
// A rendered image: 8-bit RGBA pixels, rows from the top of the image down.

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/color.h"

namespace blocksim::renderer {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Color At(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

// Writes an 8-bit RGB PNG with libpng (the image is opaque: alpha is dropped). Equal images give
// equal files (no time stamp). Throws Error naming the path and the system's reason.
void WritePng(const Image& image, const std::string& path);

}  // namespace blocksim::renderer
