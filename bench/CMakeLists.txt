# Benchmarks (Google Benchmark). Each executable measures one area.
add_executable(blocksim_bench_render render_bench.cc)
target_link_libraries(blocksim_bench_render PRIVATE blocksim::renderer PNG::PNG benchmark::benchmark)
blocksim_warnings(blocksim_bench_render)

add_executable(blocksim_bench_simulation simulation_bench.cc fused_figure4.cc)
target_link_libraries(blocksim_bench_simulation PRIVATE blocksim::loader blocksim::blocks
                      benchmark::benchmark)
target_compile_definitions(blocksim_bench_simulation PRIVATE
                           BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
blocksim_warnings(blocksim_bench_simulation)

add_executable(blocksim_bench_sweep sweep_bench.cc)
target_link_libraries(blocksim_bench_sweep PRIVATE blocksim_app benchmark::benchmark)
target_compile_definitions(blocksim_bench_sweep PRIVATE BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
blocksim_warnings(blocksim_bench_sweep)

add_executable(blocksim_bench_startup startup_bench.cc)
target_link_libraries(blocksim_bench_startup PRIVATE benchmark::benchmark)
target_compile_definitions(blocksim_bench_startup PRIVATE
                           BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BLOCKSIM_EXE="$<TARGET_FILE:blocksim>")
add_dependencies(blocksim_bench_startup blocksim)
blocksim_warnings(blocksim_bench_startup)

add_executable(blocksim_bench_scale scale_bench.cc)
target_link_libraries(blocksim_bench_scale PRIVATE blocksim::loader blocksim::blocks
                      benchmark::benchmark)
target_compile_definitions(blocksim_bench_scale PRIVATE BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
blocksim_warnings(blocksim_bench_scale)

# Counts the heap through its own malloc family, so it needs an executable of its own.
add_executable(blocksim_bench_memory memory_bench.cc)
target_link_libraries(blocksim_bench_memory PRIVATE blocksim::loader blocksim::blocks
                      benchmark::benchmark)
blocksim_warnings(blocksim_bench_memory)
