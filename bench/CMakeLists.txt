# Benchmarks (Google Benchmark). Run: build/release/bin/hscot_bench   (see docs/performance.md)
add_executable(hscot_bench SolveBench.cpp)
target_link_libraries(hscot_bench PRIVATE hscot::hscot benchmark::benchmark_main)
hscot_set_warnings(hscot_bench)
