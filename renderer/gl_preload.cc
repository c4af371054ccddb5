#include "renderer/gl_preload.h"

#include <exception>
#include <system_error>

#include "renderer/font.h"
#include "renderer/gl_canvas.h"
#include "renderer/gl_library.h"
#include "renderer/layout.h"
#include "renderer/render.h"
#include "renderer/theme.h"

namespace blocksim::renderer {
namespace {

// Each kind of draw a figure makes, once, on a canvas of the first figure's size: a filled
// rectangle, a line (its coverage passes) and a text (a texture quad). The canvas leaves its
// context kept, its shaders compiled for those draws, and Mesa keeps a framebuffer of that size.
void WarmUp(int width, int height) {
  const Theme theme{};
  const Font font(DefaultFontPath());
  GlCanvas canvas(width, height, font, theme.background);
  canvas.DrawRectangle({0, 0, 8, 8}, theme.text);
  canvas.DrawPath({{{0, 0}, {8, 8}}}, {.color = theme.text});
  canvas.DrawText({.text = "warm-up", .size = 12, .anchor = {8, 20}}, theme.text);
  canvas.Finish();
}

}  // namespace

GlPreload::GlPreload(int width, int height) {
  // Opened once in a process, the library has kept contexts already: its earlier figures'.
  if (GlLibraryLoaded()) return;
  try {
    thread_ = std::thread([width, height] {
      try {
        WarmUp(width, height);
      } catch (const std::exception&) {
        // Left for the first figure, which tries again and reports it.
      }
    });
  } catch (const std::system_error&) {
    // No thread to be had: the first figure makes everything ready itself.
  }
}

GlPreload::~GlPreload() { Wait(); }

void GlPreload::Wait() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace blocksim::renderer
