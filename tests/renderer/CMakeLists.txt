blocksim_test(NAME renderer_tests
  SOURCES
    color_test.cc
    decimate_test.cc
    figure_test.cc
    geometry_test.cc
    layout_test.cc
    png_reader.cc
    render_test.cc
    stroke_test.cc
    text_test.cc
    ticks_test.cc
  DEPS blocksim_test_support blocksim::renderer PNG::PNG)
