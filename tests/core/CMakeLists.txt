blocksim_test(NAME engine_tests
  SOURCES
    compile_errors_test.cc
    events_test.cc
    local_events_test.cc
    exact_switching_test.cc
    parameters_test.cc
    progress_test.cc
    rejected_steps_test.cc
    run_state_test.cc
    sample_hits_test.cc
    signal_log_test.cc
    simulation_errors_test.cc
    solver_accuracy_test.cc
    state_reset_test.cc
    unread_outputs_test.cc
    step_profile_test.cc
    time_grid_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks Threads::Threads)

# Counts heap allocations with a replaced global operator new, so it needs a binary of its own.
blocksim_test(NAME engine_allocation_tests SOURCES allocation_test.cc DEPS blocksim::blocks)
