# Benchmarks (Google Benchmark), one program: every bench/*Bench.cpp. Run: build/release/bin/hscot_bench
# (see docs/performance.md).
file(GLOB HSCOT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Bench.cpp)
add_executable(hscot_bench ${HSCOT_BENCH_SOURCES})
target_link_libraries(hscot_bench PRIVATE hscot::hscot hscot::study PkgConfig::HTTPLIB benchmark::benchmark_main)
hscot_set_warnings(hscot_bench)
hscot_precompile_headers(hscot_bench <benchmark/benchmark.h>)
