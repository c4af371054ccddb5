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

// Writes an 8-bit RGB PNG with libpng (the image is opaque). Throws Error naming the path. The
// image is taken by value and turned into RGB rows in place, so that an image moved in (a figure
// just rendered) is written without a copy.
void WritePng(Image image, const std::string& path);

}  // namespace blocksim::renderer
