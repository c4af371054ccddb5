#pragma once
// The drawing backend: the few primitives the painter needs, in pixel coordinates (origin top
// left, y down). The OSMesa canvas implements them with OpenGL; anything else that can draw
// anti-aliased lines and text (another rasterizer, a recorder for tests) can stand in for it.

#include <optional>
#include <vector>

#include "renderer/color.h"
#include "renderer/geometry.h"
#include "renderer/layout.h"

namespace blocksim::renderer {

class Canvas {
 public:
  virtual ~Canvas() = default;

  // Restricts later drawing to the pixels inside `rect` (edges rounded outwards), or lifts it.
  virtual void SetClip(const std::optional<Rect>& rect) = 0;

  // Fills a rectangle, blending by the colour's alpha, without anti-aliasing: callers pass whole
  // pixel edges for crisp frames, ticks and grid lines.
  virtual void DrawRectangle(const Rect& rect, const Color& fill) = 0;

  // Strokes the polylines of one series as one shape: where its pieces overlap (joins, dashes,
  // a line that folds back) a pixel is not drawn twice.
  virtual void DrawPath(const std::vector<Polyline>& lines, const LineStyle& style) = 0;

  virtual void DrawText(const TextItem& text, const Color& color) = 0;
};

}  // namespace blocksim::renderer
