# One test executable per area; each folder's CMakeLists.txt declares its own. tests/support is
# what several areas share; tests/fuzz builds only with BLOCKSIM_FUZZ (scripts/fuzz.sh);
# tests/sanitizers and tests/cluster hold the data of scripts/sanitize.sh and
# scripts/test-cluster.sh. tests/docs follows README.md and docs/ (docs/README.md).
add_subdirectory(support)
add_subdirectory(blocks)
add_subdirectory(cli)
add_subdirectory(core)
add_subdirectory(docs)
add_subdirectory(fuzz)
add_subdirectory(loader)
add_subdirectory(paper)
add_subdirectory(renderer)
add_subdirectory(study)
