#pragma once
// The renderer's entry points: a Figure in, pixels or a PNG file out, off-screen and
// deterministic (the same figure gives the same bytes).
//
//   renderer::Figure figure{.width = 800, .height = 500, .title = "Speed"};
//   renderer::Axes& axes = figure.axes.emplace_back();
//   axes.x_label = "time (s)";
//   axes.series.push_back({.x = t, .y = omega, .label = "NLESO"});
//   renderer::RenderPng(figure, "speed.png");

#include <string>

#include "renderer/figure.h"
#include "renderer/image.h"

namespace blocksim::renderer {

inline constexpr char kDejaVuSansPath[] = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// $BLOCKSIM_FONT when it is set, else DejaVu Sans where Debian's fonts-dejavu-core puts it.
std::string DefaultFontPath();

struct RenderOptions {
  std::string font_path = DefaultFontPath();
};

// Throws FigureError for a figure that cannot be drawn (see ValidateFigure), Error for a
// missing font or a GL failure.
Image RenderImage(const Figure& figure, const RenderOptions& options = {});

// Renders and writes an 8-bit RGB PNG atomically: a temporary file renamed over `path`.
void RenderPng(const Figure& figure, const std::string& path, const RenderOptions& options = {});

}  // namespace blocksim::renderer
