# Run generation alone, linked against blocksim::study only: a runner can build and run studies
# without the XML parser.
blocksim_test(NAME study_tests
  SOURCES
    counter_random_test.cc
    distribution_test.cc
    grid_values_test.cc
    shard_test.cc
    standard_normal_test.cc
    study_check_test.cc
    study_runs_test.cc
    study_statistics_test.cc
  DEPS blocksim::study Threads::Threads)

# Study files: the parser, its errors, the schema, the shipped studies and their documentation.
blocksim_test(NAME study_file_tests
  SOURCES
    shipped_studies_test.cc
    study_errors_test.cc
    study_file_util.cc
    study_parser_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks)
