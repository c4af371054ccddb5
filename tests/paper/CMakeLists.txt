blocksim_test(NAME paper_tests
  SOURCES paper_claims_test.cc paper_numbers_test.cc paper_run.cc sampled_controller_test.cc
  DEPS blocksim::loader blocksim::blocks)

# Counts heap allocations with a replaced global operator new, so it needs a binary of its own.
blocksim_test(NAME paper_allocation_tests SOURCES allocation_test.cc
  DEPS blocksim::loader blocksim::blocks)
