# The blocksim command line. Its pieces live in a static library so that the tests can drive the
# whole CLI in-process; the executable is only main.cc.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version.h @ONLY)

# `blocksim draw` lays diagrams out with Graphviz (Debian's libgraphviz-dev).
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)

add_library(blocksim_app STATIC
  block_docs.cc
  blocks_command.cc
  cli.cc
  csv_reader.cc
  diagram_graph.cc
  diagram_labels.cc
  draw_command.cc
  error_report.cc
  feedback_wires.cc
  figure_builder.cc
  graphviz_render.cc
  key_parameters.cc
  metrics.cc
  paper_report.cc
  plot_command.cc
  prepared_diagram.cc
  progress_bar.cc
  report_command.cc
  run_command.cc
  study_runner.cc
  validate_command.cc)
target_include_directories(blocksim_app PUBLIC
  ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(blocksim_app PUBLIC
  blocksim::loader blocksim::blocks blocksim::renderer CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::GVC)
target_compile_features(blocksim_app PUBLIC cxx_std_20)
blocksim_warnings(blocksim_app)

add_executable(blocksim main.cc)
target_link_libraries(blocksim PRIVATE blocksim_app)
blocksim_warnings(blocksim)
install(TARGETS blocksim)

# Regenerates docs/blocks.md from the block registry (the cli tests fail when it is stale).
add_custom_target(blocks_doc
  COMMAND blocksim blocks --markdown > ${PROJECT_SOURCE_DIR}/docs/blocks.md
  DEPENDS blocksim
  COMMENT "Writing docs/blocks.md"
  VERBATIM)
