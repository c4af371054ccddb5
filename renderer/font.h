#pragma once
// Glyph rendering with FreeType: hinted glyphs at whole-pixel pen positions, advances with
// kerning pairs (FT_Get_Kerning), 8-bit anti-aliased coverage. Strings are UTF-8.
//
// A Font keeps a glyph cache and the FreeType face, so it is not safe to use from two threads
// at once; each render makes its own.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "renderer/text.h"

namespace blocksim::renderer {

// Coverage of a drawn string, row 0 at the top. The pen started at (pen_x, baseline) in bitmap
// pixel coordinates (the corner between pixels, as FreeType places glyphs).
struct TextBitmap {
  int width = 0;
  int height = 0;
  int pen_x = 0;
  int baseline = 0;
  std::vector<std::uint8_t> coverage;  // width * height, 0..255
};

class Font : public TextMeasurer {
 public:
  // Throws Error naming the path when the file is missing or is not a font FreeType can read.
  explicit Font(const std::string& path);
  ~Font() override;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  TextExtent Measure(std::string_view utf8, double size) const override;
  LineMetrics Line(double size) const override;
  TextBitmap Rasterize(std::string_view utf8, double size) const;

 private:
  struct Glyph {
    int left = 0;  // bitmap offset from the pen: right, and up to its top row
    int top = 0;
    int width = 0;
    int height = 0;
    long advance = 0;  // 26.6 fixed point
    std::vector<std::uint8_t> coverage;
  };
  struct PlacedGlyph {
    const Glyph* glyph;
    long pen_x;  // 26.6, from the start of the string
  };
  struct Face;

  const Glyph& LoadGlyph(unsigned glyph_index, long size_26_6) const;
  // Glyphs of the string with their pen positions; `advance` receives the total (26.6).
  std::vector<PlacedGlyph> Shape(std::string_view utf8, double size, long* advance) const;
  void SetSize(long size_26_6) const;

  std::unique_ptr<Face> face_;
  mutable long current_size_ = 0;
  mutable std::map<std::pair<long, unsigned>, Glyph> cache_;
};

}  // namespace blocksim::renderer
