blocksim_test(NAME paper_tests
  SOURCES paper_claims_test.cc paper_numbers_test.cc paper_run.cc
  DEPS blocksim::loader blocksim::blocks)
