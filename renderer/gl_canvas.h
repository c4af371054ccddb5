#pragma once
// The OpenGL canvas: legacy (compatibility profile) GL drawing into an OSMesa buffer in memory,
// with no display. Mesa's software rasterizer is deterministic, so the same calls give the same
// pixels.
//
// Anti-aliasing without multisampling: a path's triangles (see stroke.h) write their coverage
// into the destination alpha channel with a MAX blend, then one rectangle over the path's
// bounding box blends the colour in by that alpha (GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA), and
// the alpha is reset to zero. Overlapping triangles of one path thus never darken a pixel twice.
// Text is a coverage bitmap from FreeType drawn as a GL_ALPHA texture at whole pixels.

#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/canvas.h"
#include "renderer/font.h"
#include "renderer/image.h"

struct osmesa_context;

namespace blocksim::renderer {

struct GlLibrary;

class GlCanvas final : public Canvas {
 public:
  // Makes an OSMesa context current on this thread, a kept one or a new one
  // (gl_context_pool.h), loading Mesa if this is the process's first canvas (gl_library.h); its
  // destruction keeps the context for the next canvas. Throws Error if Mesa cannot be loaded or
  // cannot draw.
  GlCanvas(int width, int height, const Font& font, const Color& background);
  ~GlCanvas() override;
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  void SetClip(const std::optional<Rect>& rect) override;
  void DrawRectangle(const Rect& rect, const Color& fill) override;
  void DrawPath(const std::vector<Polyline>& lines, const LineStyle& style) override;
  void DrawText(const TextItem& text, const Color& color) override;

  // Waits for GL to finish and hands over the pixels, top row first (OSMesa's rows run bottom
  // up): the canvas's last call, after which it draws nothing.
  Image Finish();

 private:
  void FillQuad(const Rect& rect);
  // Deletes the texture and unbinds the context, once: at Finish or at destruction.
  void Release();

  const GlLibrary& gl_;
  osmesa_context* context_ = nullptr;
  int width_;
  int height_;
  const Font& font_;
  std::vector<std::uint8_t> buffer_;
  unsigned texture_ = 0;
  bool released_ = false;
};

}  // namespace blocksim::renderer
