blocksim_test(NAME renderer_tests
  SOURCES
    color_test.cc
    decimate_test.cc
    figure_test.cc
    geometry_test.cc
    gl_context_pool_test.cc
    layout_test.cc
    png_reader.cc
    render_test.cc
    stroke_test.cc
    text_test.cc
    ticks_test.cc
  DEPS blocksim_test_support blocksim::renderer PNG::PNG)

# Whether the graphics library is open is a property of the process, so this test has a binary
# of its own.
blocksim_test(NAME gl_preload_tests SOURCES gl_preload_test.cc
  DEPS blocksim_test_support blocksim::renderer)
