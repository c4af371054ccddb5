# The figure renderer: figure model, layout (plain C++), OpenGL drawing into an OSMesa buffer,
# FreeType text and libpng output. See docs/renderer.md.
blocksim_library(NAME renderer
  SOURCES
    color.cc
    decimate.cc
    figure.cc
    font.cc
    geometry.cc
    gl_canvas.cc
    image.cc
    inset_layout.cc
    layout.cc
    legend_layout.cc
    painter.cc
    panel_layout.cc
    render.cc
    stroke.cc
    text.cc
    ticks.cc
  DEPS blocksim::base
  PRIVATE_DEPS PkgConfig::OSMESA PNG::PNG Freetype::Freetype)

# A 2x2 example figure (step responses, a sharp peak with an inset), written to the given path.
add_executable(blocksim_render_demo examples/render_demo.cc)
target_link_libraries(blocksim_render_demo PRIVATE blocksim::renderer)
blocksim_warnings(blocksim_render_demo)
