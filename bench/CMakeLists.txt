# Benchmarks (Google Benchmark). Each executable measures one area.
add_executable(blocksim_bench_render render_bench.cc)
target_link_libraries(blocksim_bench_render PRIVATE blocksim::renderer benchmark::benchmark)
blocksim_warnings(blocksim_bench_render)
