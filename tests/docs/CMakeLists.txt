# The docs test: README.md and docs/*.md followed block by block (docs/README.md), with the
# programs the docs name on PATH.
blocksim_test(NAME docs_tests
  SOURCES
    doc_blocks.cc
    doc_blocks_test.cc
    docs_test.cc
    output_match.cc
    output_match_test.cc
  DEPS blocksim_test_support blocksim::loader blocksim::blocks pugixml::pugixml
       nlohmann_json::nlohmann_json)
# The test's copy of the source tree gets this build as its build/.
target_compile_definitions(docs_tests PRIVATE BLOCKSIM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(docs_tests blocksim blocksim_render_demo)
