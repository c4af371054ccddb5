# What many test areas need: the source tree, a scratch directory per test, the file:line:col
# error check and schema validation.
add_library(blocksim_test_support STATIC
  error_expectations.cc
  mapped_libraries.cc
  scratch_dir.cc
  source_tree.cc
  xml_schema.cc)
target_include_directories(blocksim_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_test_support PUBLIC GTest::gtest PRIVATE blocksim::base)
blocksim_warnings(blocksim_test_support)
