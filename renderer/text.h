#pragma once
// Text measurement and placement, shared by the layout (which only measures) and the canvas
// (which draws). Sizes are in pixels; "ascent" and "descent" measure the inked glyphs above and
// below the baseline, so that labels can be centred on what is actually visible.

#include <string_view>

#include "renderer/geometry.h"

namespace blocksim::renderer {

struct TextExtent {
  double width = 0;    // advance width of the whole string, kerning included
  double ascent = 0;   // ink above the baseline
  double descent = 0;  // ink below the baseline (positive downwards)
};

struct LineMetrics {
  double ascender = 0;  // the font's line ascender and descender at this size
  double descender = 0;
};

class TextMeasurer {
 public:
  virtual ~TextMeasurer() = default;
  virtual TextExtent Measure(std::string_view utf8, double size) const = 0;
  virtual LineMetrics Line(double size) const = 0;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kBaseline, kTop, kCenter, kBottom };  // top/center/bottom of the ink

// Where the pen starts (the left end of the baseline, in the text's own frame) for text whose
// aligned point is `anchor`. Vertical text reads upwards: its frame is turned 90 degrees
// counter-clockwise about the anchor, so its baseline runs up the image.
Point PenOrigin(const TextExtent& extent, Point anchor, HAlign h, VAlign v, bool vertical);

}  // namespace blocksim::renderer
