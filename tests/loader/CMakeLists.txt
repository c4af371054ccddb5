blocksim_test(NAME loader_tests
  SOURCES
    compile_loaded_test.cc
    expression_test.cc
    figure_test.cc
    fuzz_findings_test.cc
    loader_errors_test.cc
    loader_test.cc
    loader_test_util.cc
    model_test.cc
    output_names_test.cc
    round_trip_test.cc
    schema_test.cc
    seed_test.cc
    test_blocks.cc
    xml_source_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks)
