blocksim_test(NAME adrc_block_tests
  SOURCES
    adrc_law_test.cc
    discrete_observer_test.cc
    fal_test.cc
    observer_test.cc
    performance_index_test.cc
    pmdc_motor_test.cc
    registry_test.cc
    simulation_test.cc
    state_error_feedback_test.cc
    tracking_differentiator_test.cc
  DEPS blocksim::blocks)
