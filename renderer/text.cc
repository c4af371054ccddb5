#include "renderer/text.h"

namespace blocksim::renderer {

Point PenOrigin(const TextExtent& extent, Point anchor, HAlign h, VAlign v, bool vertical) {
  // Offsets of the pen from the anchor along the baseline (u) and against it, upwards (w).
  double u = 0;
  if (h == HAlign::kCenter) u = -extent.width / 2;
  if (h == HAlign::kRight) u = -extent.width;
  double w = 0;
  if (v == VAlign::kTop) w = -extent.ascent;
  if (v == VAlign::kCenter) w = -(extent.ascent - extent.descent) / 2;
  if (v == VAlign::kBottom) w = extent.descent;
  // Horizontal text: u runs right (+x), up is -y. Vertical: u runs up (-y), up is -x.
  return vertical ? Point{anchor.x - w, anchor.y - u} : Point{anchor.x + u, anchor.y - w};
}

}  // namespace blocksim::renderer
