#include "renderer/gl_canvas.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/base/errors.h"
#include "renderer/gl_context_pool.h"
#include "renderer/gl_library.h"
#include "renderer/stroke.h"

namespace blocksim::renderer {
namespace {

// A triangle vertex as GL reads it: the coverage goes into the alpha of the colour.
struct GlVertex {
  float x;
  float y;
  std::uint8_t rgba[4];
};

std::vector<CoverageVertex> PathTriangles(const std::vector<Polyline>& lines,
                                          const LineStyle& style) {
  std::vector<CoverageVertex> triangles;
  const std::vector<double> pattern = DashPattern(style.dash, style.width);
  for (const Polyline& line : lines) {
    if (pattern.empty()) {
      AppendStroke(line, style.width, &triangles);
      continue;
    }
    for (const Polyline& dash : DashPolyline(line, pattern, style.width)) {
      AppendStroke(dash, style.width, &triangles);
    }
  }
  return triangles;
}

// The corners of `rect` for GL_QUADS, clockwise on screen from the top left.
std::array<float, 8> QuadCorners(const Rect& rect) {
  return {static_cast<float>(rect.left),  static_cast<float>(rect.top),
          static_cast<float>(rect.right), static_cast<float>(rect.top),
          static_cast<float>(rect.right), static_cast<float>(rect.bottom),
          static_cast<float>(rect.left),  static_cast<float>(rect.bottom)};
}

// Rotates a top-down coverage bitmap a quarter turn counter-clockwise.
std::vector<std::uint8_t> RotateCounterClockwise(const TextBitmap& bitmap) {
  std::vector<std::uint8_t> rotated(bitmap.coverage.size());
  for (int r = 0; r < bitmap.height; ++r) {
    for (int c = 0; c < bitmap.width; ++c) {
      rotated[(bitmap.width - 1 - c) * bitmap.height + r] = bitmap.coverage[r * bitmap.width + c];
    }
  }
  return rotated;
}

}  // namespace

GlCanvas::GlCanvas(int width, int height, const Font& font, const Color& background)
    : gl_(Gl()), width_(width), height_(height), font_(font) {
  context_ = TakeGlContext(gl_);
  if (context_ == nullptr) throw Error({}, "renderer: OSMesa cannot create a GL context");
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!gl_.OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    KeepGlContext(context_);
    throw Error({}, "renderer: OSMesa cannot draw a " + std::to_string(width) + "x" +
                        std::to_string(height) + " image");
  }
  // What an earlier canvas's draws may have left set in a kept context and the clear obeys.
  gl_.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.glDisable(GL_SCISSOR_TEST);
  gl_.glViewport(0, 0, width, height);
  gl_.glMatrixMode(GL_PROJECTION);
  gl_.glLoadIdentity();
  gl_.glOrtho(0, width, height, 0, -1, 1);  // pixel coordinates, y down
  gl_.glMatrixMode(GL_MODELVIEW);
  gl_.glLoadIdentity();
  gl_.glDisable(GL_DEPTH_TEST);
  gl_.glDisable(GL_DITHER);
  gl_.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // The alpha channel is kept at zero: DrawPath uses it as scratch space for coverage.
  gl_.glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 0);
  gl_.glClear(GL_COLOR_BUFFER_BIT);
  gl_.glEnable(GL_BLEND);
  gl_.glGenTextures(1, &texture_);
  gl_.glBindTexture(GL_TEXTURE_2D, texture_);
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

GlCanvas::~GlCanvas() {
  Release();
  KeepGlContext(context_);
}

void GlCanvas::Release() {
  if (released_) return;
  gl_.glDeleteTextures(1, &texture_);
  gl_.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  released_ = true;
}

void GlCanvas::SetClip(const std::optional<Rect>& rect) {
  if (!rect) {
    gl_.glDisable(GL_SCISSOR_TEST);
    return;
  }
  const int left = static_cast<int>(std::floor(rect->left));
  const int right = static_cast<int>(std::ceil(rect->right));
  const int top = static_cast<int>(std::floor(rect->top));
  const int bottom = static_cast<int>(std::ceil(rect->bottom));
  gl_.glEnable(GL_SCISSOR_TEST);
  // Scissor boxes are in GL window coordinates, whose rows count from the bottom.
  gl_.glScissor(left, height_ - bottom, std::max(0, right - left), std::max(0, bottom - top));
}

void GlCanvas::FillQuad(const Rect& rect) {
  const std::array<float, 8> v = QuadCorners(rect);
  gl_.glEnableClientState(GL_VERTEX_ARRAY);
  gl_.glVertexPointer(2, GL_FLOAT, 0, v.data());
  gl_.glDrawArrays(GL_QUADS, 0, 4);
  gl_.glDisableClientState(GL_VERTEX_ARRAY);
}

void GlCanvas::DrawRectangle(const Rect& rect, const Color& fill) {
  gl_.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl_.glBlendEquation(GL_FUNC_ADD);
  gl_.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.glColor4ub(fill.r, fill.g, fill.b, fill.a);
  FillQuad(rect);
}

void GlCanvas::DrawPath(const std::vector<Polyline>& lines, const LineStyle& style) {
  const std::vector<CoverageVertex> triangles = PathTriangles(lines, style);
  if (triangles.empty()) return;
  std::vector<GlVertex> vertices(triangles.size());
  Rect box{triangles[0].x, triangles[0].y, triangles[0].x, triangles[0].y};
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const CoverageVertex& t = triangles[i];
    const auto alpha = static_cast<std::uint8_t>(std::lround(t.coverage * style.color.a));
    vertices[i] = {t.x, t.y, {0, 0, 0, alpha}};
    box = {std::min<double>(box.left, t.x), std::min<double>(box.top, t.y),
           std::max<double>(box.right, t.x), std::max<double>(box.bottom, t.y)};
  }
  box = {std::floor(box.left), std::floor(box.top), std::ceil(box.right), std::ceil(box.bottom)};

  // Pass 1: coverage into the alpha channel, the largest value where triangles overlap.
  gl_.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl_.glBlendEquation(GL_MAX);
  gl_.glEnableClientState(GL_VERTEX_ARRAY);
  gl_.glEnableClientState(GL_COLOR_ARRAY);
  gl_.glVertexPointer(2, GL_FLOAT, sizeof(GlVertex), &vertices[0].x);
  gl_.glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(GlVertex), vertices[0].rgba);
  gl_.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  gl_.glDisableClientState(GL_COLOR_ARRAY);
  gl_.glDisableClientState(GL_VERTEX_ARRAY);

  // Pass 2: the colour, weighted by the coverage.
  gl_.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl_.glBlendEquation(GL_FUNC_ADD);
  gl_.glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
  gl_.glColor4ub(style.color.r, style.color.g, style.color.b, 255);
  FillQuad(box);

  // Pass 3: alpha back to zero for the next path.
  gl_.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl_.glDisable(GL_BLEND);
  gl_.glColor4ub(0, 0, 0, 0);
  FillQuad(box);
  gl_.glEnable(GL_BLEND);
}

void GlCanvas::DrawText(const TextItem& text, const Color& color) {
  const TextBitmap bitmap = font_.Rasterize(text.text, text.size);
  if (bitmap.width == 0 || bitmap.height == 0) return;
  const TextExtent extent = font_.Measure(text.text, text.size);
  const Point pen = PenOrigin(extent, text.anchor, text.h, text.v, text.vertical);
  // Glyphs are hinted to whole pixels, so the pen goes to a pixel corner too.
  const double pen_x = std::round(pen.x);
  const double pen_y = std::round(pen.y);
  Rect quad;
  const std::uint8_t* pixels = bitmap.coverage.data();
  std::vector<std::uint8_t> rotated;
  int columns = bitmap.width;
  int rows = bitmap.height;
  if (text.vertical) {
    rotated = RotateCounterClockwise(bitmap);
    pixels = rotated.data();
    std::swap(columns, rows);
    quad.left = pen_x - bitmap.baseline;
    quad.top = pen_y + bitmap.pen_x - bitmap.width;
  } else {
    quad.left = pen_x - bitmap.pen_x;
    quad.top = pen_y - bitmap.baseline;
  }
  quad.right = quad.left + columns;
  quad.bottom = quad.top + rows;

  gl_.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl_.glBlendEquation(GL_FUNC_ADD);
  gl_.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.glEnable(GL_TEXTURE_2D);
  gl_.glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, columns, rows, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                   pixels);
  gl_.glColor4ub(color.r, color.g, color.b, color.a);
  const std::array<float, 8> v = QuadCorners(quad);
  const float uv[] = {0, 0, 1, 0, 1, 1, 0, 1};
  gl_.glEnableClientState(GL_VERTEX_ARRAY);
  gl_.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.glVertexPointer(2, GL_FLOAT, 0, v.data());
  gl_.glTexCoordPointer(2, GL_FLOAT, 0, uv);
  gl_.glDrawArrays(GL_QUADS, 0, 4);
  gl_.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.glDisableClientState(GL_VERTEX_ARRAY);
  gl_.glDisable(GL_TEXTURE_2D);
}

Image GlCanvas::Finish() {
  gl_.glFinish();
  // Unbound, the context writes into the buffer no more; then the buffer becomes the image, its
  // rows flipped in place: a figure's pixels are megabytes, and fresh memory costs a page fault
  // per 4 kB the first time it is touched.
  Release();
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(buffer_.begin() + top * row_bytes, buffer_.begin() + (top + 1) * row_bytes,
                     buffer_.begin() + bottom * row_bytes);
  }
  for (std::size_t i = 3; i < buffer_.size(); i += 4) buffer_[i] = 255;
  return Image{width_, height_, std::move(buffer_)};
}

}  // namespace blocksim::renderer
