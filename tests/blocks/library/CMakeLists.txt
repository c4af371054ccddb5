# Function, nonlinear and routing, table, delay and source blocks.
blocksim_test(NAME library_block_tests
  SOURCES
    bad_parameters_test.cc
    diagram_files_test.cc
    example_diagrams_test.cc
    fcn_test.cc
    math_blocks_test.cc
    nonlinear_blocks_test.cc
    source_blocks_test.cc
    table_blocks_test.cc
    transport_delay_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks)

# Counts heap allocations with a replaced global operator new, so it needs a binary of its own.
blocksim_test(NAME fcn_allocation_tests SOURCES fcn_allocation_test.cc DEPS blocksim::blocks)
