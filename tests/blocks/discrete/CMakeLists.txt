blocksim_test(NAME discrete_block_tests
  SOURCES
    discrete_linear_test.cc
    discrete_pid_test.cc
    discrete_parameter_errors_test.cc
  DEPS blocksim::loader blocksim::blocks)
