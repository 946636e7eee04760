# Google Benchmark programs (configured when SHIPMAN_BUILD_BENCHMARKS=ON): every *.cpp here
# goes into one shipman_bench; benchmark_main supplies main(), so no file defines it.
find_package(benchmark REQUIRED)
file(GLOB SHIPMAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shipman_bench ${SHIPMAN_BENCH_SOURCES})
target_link_libraries(shipman_bench PRIVATE shipman::engine shipman_heap_tuning benchmark::benchmark benchmark::benchmark_main shipman_warnings)
target_compile_definitions(shipman_bench PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
