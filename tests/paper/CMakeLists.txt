# fused_baseline_test.cc checks the benchmarks' hand-fused Figure 4 loop against the diagram.
blocksim_test(NAME paper_tests
  SOURCES adaptive_run_test.cc paper_claims_test.cc paper_numbers_test.cc paper_run.cc
          fused_baseline_test.cc
          sampled_controller_test.cc
          ${PROJECT_SOURCE_DIR}/bench/fused_figure4.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks)

# Counts heap allocations with a replaced global operator new, so it needs a binary of its own.
blocksim_test(NAME paper_allocation_tests SOURCES allocation_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks)
