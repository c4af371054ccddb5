add_subdirectory(primitives)
add_subdirectory(adrc)
add_subdirectory(discrete)
add_subdirectory(library)

# Every registered type at once: checked evaluation from its example, required parameters.
blocksim_test(NAME all_block_tests SOURCES all_blocks_test.cc DEPS blocksim::blocks)
