#include "renderer/image.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "core/base/errors.h"

namespace blocksim::renderer {
namespace {

// What libpng said when it failed, kept in plain storage: its error handler leaves by longjmp.
struct PngFailure {
  char message[256] = "";
};

// libpng's error handler must not return: it keeps the message and jumps back into Encode.
[[noreturn]] void KeepMessageAndJump(png_structp png, png_const_charp message) {
  auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(failure->message, sizeof failure->message, "%s", message);
  std::longjmp(png_jmpbuf(png), 1);
}

// A warning leaves the file as valid as without it.
void IgnoreWarning(png_structp, png_const_charp) {}

// Writes `image` into `file` as 8-bit RGB; false with `failure` set when libpng fails. Holds
// nothing with a destructor: the longjmp from KeepMessageAndJump would skip it.
bool Encode(const Image& image, std::FILE* file, PngFailure& failure) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, KeepMessageAndJump, IgnoreWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(failure.message, sizeof failure.message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  // One filter for every row instead of libpng's trial of all five per row: a figure's file
  // comes out some 3 % larger, written in two thirds of the time (docs/performance.md).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_write_info(png, info);
  // The rows are RGBA: libpng drops each pixel's fourth byte as it writes (the image is opaque).
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgba.data() + static_cast<std::size_t>(y) * row_bytes);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw Error({path}, std::string("cannot write PNG: ") + std::strerror(errno));
  PngFailure failure;
  const bool encoded = Encode(image, file, failure);
  const int encode_errno = errno;
  // The last buffered bytes reach the file here: a full disk may show only now.
  const bool closed = std::fclose(file) == 0;
  if (encoded && closed) return;
  // libpng says "Write Error" for a failed fwrite; the system's reason is still in errno.
  std::string message = encoded ? "Write Error" : failure.message;
  const int error_number = encoded ? errno : encode_errno;
  if (error_number != 0 && message.find(std::strerror(error_number)) == std::string::npos) {
    message += std::string(": ") + std::strerror(error_number);
  }
  throw Error({path}, "cannot write PNG: " + message);
}

}  // namespace blocksim::renderer
