# Every block is one header/source pair in a themed folder; the list is gathered so that adding a
# block means adding its two files and its line in a register_*.cc.
file(GLOB_RECURSE block_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
blocksim_library(NAME blocks SOURCES ${block_sources} DEPS blocksim::core)
