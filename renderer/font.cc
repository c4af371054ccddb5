#include "renderer/font.h"

#include <ft2build.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include FT_FREETYPE_H

#include "core/base/errors.h"

namespace blocksim::renderer {
namespace {

// Decodes UTF-8; a malformed byte stands for itself (read as Latin-1) rather than stopping.
std::vector<char32_t> DecodeUtf8(std::string_view text) {
  std::vector<char32_t> code_points;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xe  ? 3
                       : (lead >> 3) == 0x1e ? 4
                                             : 0;
    bool valid = length > 0 && i + length <= text.size();
    char32_t value = length == 1 ? lead : lead & (0x7f >> length);
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next >> 6) == 0x2;
      value = (value << 6) | (next & 0x3f);
    }
    code_points.push_back(valid ? value : lead);
    i += valid ? length : 1;
  }
  return code_points;
}

long ToFixed26_6(double size) { return std::lround(size * 64); }

int FloorPixels(long fixed) { return static_cast<int>(std::floor(fixed / 64.0)); }

}  // namespace

struct Font::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

Font::Font(const std::string& path) : face_(std::make_unique<Face>()) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error({path},
                "font file not found (install fonts-dejavu-core, or give another "
                "TrueType font as the font path or in BLOCKSIM_FONT)");
  }
  if (FT_Init_FreeType(&face_->library) != 0) throw Error({path}, "cannot start FreeType");
  if (FT_New_Face(face_->library, path.c_str(), 0, &face_->face) != 0 ||
      !FT_IS_SCALABLE(face_->face)) {
    throw Error({path}, "not a scalable font that FreeType can read");
  }
}

Font::~Font() = default;

void Font::SetSize(long size_26_6) const {
  if (size_26_6 == current_size_) return;
  // At 72 dpi a point is a pixel, so the character size is the size in pixels.
  if (FT_Set_Char_Size(face_->face, 0, size_26_6, 72, 72) != 0) {
    throw Error({}, "FreeType cannot set the font size " + std::to_string(size_26_6 / 64.0));
  }
  current_size_ = size_26_6;
}

const Font::Glyph& Font::LoadGlyph(unsigned glyph_index, long size_26_6) const {
  const auto key = std::pair{size_26_6, glyph_index};
  if (const auto found = cache_.find(key); found != cache_.end()) return found->second;
  SetSize(size_26_6);
  FT_Face face = face_->face;
  if (FT_Load_Glyph(face, glyph_index, FT_LOAD_DEFAULT) != 0 ||
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) {
    throw Error({}, "FreeType cannot render glyph " + std::to_string(glyph_index));
  }
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph glyph{slot->bitmap_left,
              slot->bitmap_top,
              static_cast<int>(bitmap.width),
              static_cast<int>(bitmap.rows),
              slot->advance.x,
              {}};
  glyph.coverage.resize(static_cast<std::size_t>(glyph.width) * glyph.height);
  for (int row = 0; row < glyph.height; ++row) {
    const unsigned char* source = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
    std::copy(source, source + glyph.width, glyph.coverage.begin() + row * glyph.width);
  }
  return cache_.emplace(key, std::move(glyph)).first->second;
}

std::vector<Font::PlacedGlyph> Font::Shape(std::string_view utf8, double size,
                                           long* advance) const {
  const long size_26_6 = ToFixed26_6(size);
  FT_Face face = face_->face;
  SetSize(size_26_6);  // for the kerning, even when every glyph comes from the cache
  std::vector<PlacedGlyph> placed;
  long pen = 0;
  unsigned previous = 0;
  for (char32_t code_point : DecodeUtf8(utf8)) {
    const unsigned index = FT_Get_Char_Index(face, code_point);
    const Glyph& glyph = LoadGlyph(index, size_26_6);
    if (previous != 0 && index != 0 && FT_HAS_KERNING(face)) {
      FT_Vector kerning{0, 0};
      FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &kerning);
      pen += kerning.x;
    }
    placed.push_back({&glyph, pen});
    pen += glyph.advance;
    previous = index;
  }
  *advance = pen;
  return placed;
}

TextExtent Font::Measure(std::string_view utf8, double size) const {
  long advance = 0;
  TextExtent extent;
  for (const PlacedGlyph& placed : Shape(utf8, size, &advance)) {
    if (placed.glyph->height == 0) continue;
    extent.ascent = std::max<double>(extent.ascent, placed.glyph->top);
    extent.descent = std::max<double>(extent.descent, placed.glyph->height - placed.glyph->top);
  }
  extent.width = advance / 64.0;
  return extent;
}

LineMetrics Font::Line(double size) const {
  SetSize(ToFixed26_6(size));
  const FT_Size_Metrics& metrics = face_->face->size->metrics;
  return {metrics.ascender / 64.0, -metrics.descender / 64.0};
}

TextBitmap Font::Rasterize(std::string_view utf8, double size) const {
  long advance = 0;
  const std::vector<PlacedGlyph> placed = Shape(utf8, size, &advance);
  // The ink box relative to the pen start, in pixels, y up.
  int left = 0, right = 0, top = 0, bottom = 0;
  bool any = false;
  for (const PlacedGlyph& p : placed) {
    if (p.glyph->width == 0 || p.glyph->height == 0) continue;
    const int x = FloorPixels(p.pen_x) + p.glyph->left;
    left = any ? std::min(left, x) : x;
    right = any ? std::max(right, x + p.glyph->width) : x + p.glyph->width;
    top = any ? std::max(top, p.glyph->top) : p.glyph->top;
    bottom =
        any ? std::min(bottom, p.glyph->top - p.glyph->height) : p.glyph->top - p.glyph->height;
    any = true;
  }
  TextBitmap bitmap;
  if (!any) return bitmap;
  bitmap.width = right - left;
  bitmap.height = top - bottom;
  bitmap.pen_x = -left;
  bitmap.baseline = top;
  bitmap.coverage.assign(static_cast<std::size_t>(bitmap.width) * bitmap.height, 0);
  for (const PlacedGlyph& p : placed) {
    const Glyph& glyph = *p.glyph;
    const int x0 = FloorPixels(p.pen_x) + glyph.left - left;
    const int y0 = top - glyph.top;
    for (int row = 0; row < glyph.height; ++row) {
      for (int col = 0; col < glyph.width; ++col) {
        std::uint8_t& target = bitmap.coverage[(y0 + row) * bitmap.width + x0 + col];
        target = std::max(target, glyph.coverage[row * glyph.width + col]);
      }
    }
  }
  return bitmap;
}

}  // namespace blocksim::renderer
