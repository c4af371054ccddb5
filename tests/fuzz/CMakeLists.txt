# libFuzzer targets (scripts/fuzz.sh builds and runs them): only with -DBLOCKSIM_FUZZ=ON, which
# needs clang and instruments the whole project for coverage, ASan and UBSan.
if(NOT BLOCKSIM_FUZZ)
  return()
endif()

function(blocksim_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  blocksim_warnings(${name})
endfunction()

blocksim_fuzz_target(fuzz_loader blocksim_app)
# The fuzz target copies the project's models beside each input so that includes resolve.
target_compile_definitions(fuzz_loader PRIVATE BLOCKSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
blocksim_fuzz_target(fuzz_expression blocksim::loader)
