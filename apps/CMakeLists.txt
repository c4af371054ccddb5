# The blocksim command line. Its pieces live in a static library so that the tests can drive the
# whole CLI in-process; the executable is only main.cc.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version.h @ONLY)

# `blocksim draw` lays diagrams out with Graphviz (Debian's libgraphviz-dev).
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)

add_library(blocksim_app STATIC
  band_series.cc
  bash_completion.cc
  block_docs.cc
  blocks_command.cc
  cli.cc
  csv_reader.cc
  csv_text.cc
  diagram_graph.cc
  diagram_labels.cc
  draw_command.cc
  envelope.cc
  error_report.cc
  feedback_wires.cc
  figure_builder.cc
  folder_lock.cc
  graphviz_render.cc
  histogram.cc
  interrupt_signals.cc
  kept_signals.cc
  key_parameters.cc
  logged_columns.cc
  merge_command.cc
  metrics.cc
  name_groups.cc
  output_directory.cc
  paper_report.cc
  plot_command.cc
  prepared_diagram.cc
  progress_bar.cc
  report_command.cc
  run_command.cc
  run_watch.cc
  runs_csv.cc
  seed_warning.cc
  shard_manifest.cc
  slurm_script.cc
  stale_outputs.cc
  step_profile_output.cc
  study_run_overrides.cc
  study_runner.cc
  sweep_command.cc
  sweep_figures.cc
  sweep_outputs.cc
  sweep_plots.cc
  sweep_progress.cc
  sweep_report.cc
  sweep_runs.cc
  sweep_statistics.cc
  sweep_summary.cc
  terminal_line.cc
  validate_command.cc
  varied_parameters.cc)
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
  # From the source tree, where FromFile's example file is.
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS blocksim
  COMMENT "Writing docs/blocks.md"
  VERBATIM)
