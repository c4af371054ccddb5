#include "renderer/render.h"

#include <cstdlib>

#include "core/base/atomic_file.h"
#include "renderer/font.h"
#include "renderer/gl_canvas.h"
#include "renderer/layout.h"
#include "renderer/painter.h"

namespace blocksim::renderer {

std::string DefaultFontPath() {
  const char* path = std::getenv("BLOCKSIM_FONT");
  return path != nullptr && *path != '\0' ? path : kDejaVuSansPath;
}

Image RenderImage(const Figure& figure, const RenderOptions& options) {
  ValidateFigure(figure);  // before anything is loaded, so bad input fails fast
  const Font font(options.font_path);
  const FigureLayout layout = LayoutFigure(figure, font);
  GlCanvas canvas(layout.width, layout.height, font, layout.theme.background);
  Paint(layout, canvas);
  return canvas.Finish();
}

void RenderPng(const Figure& figure, const std::string& path, const RenderOptions& options) {
  const Image image = RenderImage(figure, options);
  WriteFileAtomicallyVia(path, [&](const std::string& temp_path) { WritePng(image, temp_path); });
}

}  // namespace blocksim::renderer
