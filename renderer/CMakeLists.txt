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
    gl_context_pool.cc
    gl_library.cc
    gl_preload.cc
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
  PRIVATE_DEPS PNG::PNG Freetype::Freetype ${CMAKE_DL_LIBS})
# libOSMesa is opened at the first figure (gl_library.cc), not linked: only its headers here, and
# its soname (libOSMesa.so.8 from libOSMesa.so.8.0.0) for dlopen.
target_include_directories(blocksim_renderer PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(BLOCKSIM_OSMESA_FILE NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${BLOCKSIM_OSMESA_FILE}" osmesa_real_file)
get_filename_component(osmesa_file_name "${osmesa_real_file}" NAME)
string(REGEX MATCH "^lib[^/]*\\.so\\.[0-9]+" osmesa_soname "${osmesa_file_name}")
if(NOT osmesa_soname)
  message(FATAL_ERROR "cannot tell the soname of ${osmesa_real_file}")
endif()
target_compile_definitions(blocksim_renderer PRIVATE BLOCKSIM_OSMESA_LIBRARY="${osmesa_soname}")

# A 2x2 example figure (step responses, a sharp peak with an inset), written to the given path.
add_executable(blocksim_render_demo examples/render_demo.cc)
target_link_libraries(blocksim_render_demo PRIVATE blocksim::renderer)
blocksim_warnings(blocksim_render_demo)
