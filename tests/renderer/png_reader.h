#pragma once
// Decodes a PNG file with libpng into RGBA pixels, so that tests check what was written.

#include <string>

#include "renderer/image.h"

namespace blocksim::renderer::testing {

Image ReadPng(const std::string& path);

}  // namespace blocksim::renderer::testing
