# The command line: most tests drive RunBlocksim in-process; binary_test.cc runs the installed
# shape of the program (the blocksim executable) for exit codes and output streams.
blocksim_test(NAME cli_tests
  SOURCES
    binary_test.cc
    block_docs_test.cc
    cli_test.cc
    conventions_test.cc
    csv_reader_test.cc
    diagram_graph_test.cc
    draw_test.cc
    feedback_wires_test.cc
    merge_test.cc
    metrics_test.cc
    output_safety_test.cc
    paper_legend_test.cc
    plot_test.cc
    progress_bar_test.cc
    run_interrupt_test.cc
    run_limits_test.cc
    run_test.cc
    runs_csv_test.cc
    slurm_script_test.cc
    step_profile_test.cc
    study_runner_test.cc
    sweep_interrupt_test.cc
    sweep_progress_test.cc
    sweep_summary_test.cc
    sweep_test.cc
    time_grid_cli_test.cc
    validate_test.cc
  DEPS blocksim_test_support blocksim_app PNG::PNG Threads::Threads)
target_compile_definitions(cli_tests PRIVATE BLOCKSIM_EXE="$<TARGET_FILE:blocksim>")
add_dependencies(cli_tests blocksim)

# Whether Mesa is loaded is a property of the process, so this test has a binary of its own.
blocksim_test(NAME lazy_graphics_tests SOURCES lazy_graphics_test.cc
  DEPS blocksim_test_support blocksim_app)

# The figures of a sweep and their statistics, from runs built in the tests (no simulation).
blocksim_test(NAME sweep_figures_tests
  SOURCES
    band_series_test.cc
    envelope_test.cc
    histogram_test.cc
    name_groups_test.cc
    sweep_figures_test.cc
  DEPS blocksim_test_support blocksim_app)
