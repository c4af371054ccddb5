// Canvases pass their OSMesa context on: a figure takes the context an earlier one kept, and
// draws on it exactly what it draws on a fresh one, whatever the earlier figure left set.

#include "renderer/gl_context_pool.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "renderer/font.h"
#include "renderer/gl_canvas.h"
#include "renderer/gl_library.h"
#include "renderer/layout.h"
#include "renderer/render.h"
#include "renderer/theme.h"

namespace blocksim::renderer {
namespace {

Figure Line() {
  Figure figure{.width = 300, .height = 200, .title = "line"};
  figure.axes.push_back({.x_label = "x", .series = {{.x = {0, 1}, .y = {0, 1}, .label = "a"}}});
  return figure;
}

// Clipped panels, an inset, dashes, rotated text: a figure whose draws change much of their
// context's state on the way.
Figure Busy() {
  Figure figure{.width = 500, .height = 400, .rows = 1, .cols = 2, .title = "busy"};
  for (int col = 0; col < 2; ++col) {
    figure.axes.push_back(
        {.col = col,
         .y_label = "y",
         .series = {{.x = {0, 0.5, 1}, .y = {1, -3, 2}, .label = "b", .dash = DashStyle::kDashed}},
         .insets = {{.x0 = 0.4, .x1 = 0.6, .y0 = -3, .y1 = 0}}});
  }
  return figure;
}

TEST(GlContextPool, AFigureTakesTheContextAnEarlierOneKept) {
  RenderImage(Line());
  const int made = GlContextsMade();
  EXPECT_GE(made, 1);
  RenderImage(Busy());
  RenderImage(Line());
  EXPECT_EQ(GlContextsMade(), made);
}

// The image of `figure` drawn on a fresh context: every kept context taken, the next one taken
// is made, and is then the only one kept.
Image OnAFreshContext(const Figure& figure) {
  const GlLibrary& gl = Gl();
  std::vector<osmesa_context*> held;
  const int made = GlContextsMade();
  do {
    held.push_back(TakeGlContext(gl));
  } while (held.back() != nullptr && GlContextsMade() == made);
  EXPECT_NE(held.back(), nullptr);
  KeepGlContext(held.back());
  held.pop_back();
  Image image = RenderImage(figure);
  for (osmesa_context* context : held) KeepGlContext(context);
  EXPECT_EQ(GlContextsMade(), made + 1);
  return image;
}

TEST(GlContextPool, AKeptContextDrawsAsAFreshOne) {
  RenderImage(Busy());  // leaves its context kept, with the state its draws set
  const Image on_kept = RenderImage(Line());
  EXPECT_EQ(on_kept.rgba, OnAFreshContext(Line()).rgba);
}

// A canvas given up in the middle of its drawing (an error thrown from a figure's painting) keeps
// its context clipped and writing alpha only, its framebuffer of the next figure's size holding a
// line: the next figure clears all of it.
TEST(GlContextPool, AContextGivenUpMidDrawingDrawsAsAFreshOne) {
  const Figure line = Line();
  {
    const Font font(DefaultFontPath());
    GlCanvas canvas(line.width, line.height, font, Theme().background);
    canvas.SetClip(Rect{10, 10, 60, 40});
    canvas.DrawPath({{{0, 0}, {300, 200}}}, {.color = {200, 0, 0, 255}, .width = 8});
  }
  const Image on_kept = RenderImage(line);
  EXPECT_EQ(on_kept.rgba, OnAFreshContext(line).rgba);
}

// Canvases on two threads at once each hold a context of their own, and draw what one thread
// alone draws.
TEST(GlContextPool, TwoThreadsDrawAtOnce) {
  const Image line_alone = RenderImage(Line());
  const Image busy_alone = RenderImage(Busy());
  std::vector<Image> lines(4), busies(4);
  std::thread other([&] {
    for (Image& image : busies) image = RenderImage(Busy());
  });
  for (Image& image : lines) image = RenderImage(Line());
  other.join();
  for (const Image& image : lines) EXPECT_EQ(image.rgba, line_alone.rgba);
  for (const Image& image : busies) EXPECT_EQ(image.rgba, busy_alone.rgba);
}

}  // namespace
}  // namespace blocksim::renderer
