foreach(area primitives adrc library)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Every registered type at once: checked evaluation from its example, required parameters.
blocksim_test(NAME all_block_tests SOURCES all_blocks_test.cc DEPS blocksim::blocks)
