# blocksim_sanitizers(<list> <fuzz>): compiles and links every target defined after the call
# (the whole project, when called before its add_subdirectory lines) with the sanitizers in
# <list> ("address,undefined"). An undefined-behaviour report stops the program, so that no test
# or fuzz run can pass with one. With <fuzz> on, every target also gets libFuzzer's coverage
# instrumentation, and an empty <list> means address,undefined: the fuzzer only learns about the
# code it calls from that code's instrumentation.
function(blocksim_sanitizers sanitizers fuzz)
  if(fuzz)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "BLOCKSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
    endif()
    if(NOT sanitizers)
      set(sanitizers "address,undefined")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  if(sanitizers)
    add_compile_options(-fsanitize=${sanitizers} -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=${sanitizers})
  endif()
endfunction()

# blocksim_library(NAME <name> SOURCES ... DEPS ...): a library target blocksim_<name> with the
# alias blocksim::<name>, the repository root as include root ("core/block.h") in the build and
# include/blocksim once installed, and the project's warning set.
function(blocksim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports -Wrestrict on plain std::string concatenation at -O3 (GCC bug 105329): a
  # false positive, silenced so that warnings can stay errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(BLOCKSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(blocksim_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target blocksim_${ARG_NAME})
  add_library(${target} ${ARG_SOURCES})
  add_library(blocksim::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME} OUTPUT_NAME blocksim_${ARG_NAME})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/blocksim>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  blocksim_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY BLOCKSIM_EXPORTED_TARGETS ${target})
endfunction()

# blocksim_test(NAME <name> SOURCES ... DEPS ...): a GoogleTest executable whose tests ctest
# discovers one by one.
function(blocksim_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  blocksim_warnings(${ARG_NAME})
  include(GoogleTest)
  gtest_discover_tests(${ARG_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "BLOCKSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                       DISCOVERY_TIMEOUT 60)
endfunction()
