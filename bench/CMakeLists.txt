# Google Benchmark suite: every figure is read as a ratio against OCCT measured in the same
# run (scripts/bench). Built with the project so that it keeps compiling; never a test.
find_package(benchmark REQUIRED)
add_executable(bench_bezier bench_bezier.cpp)
target_link_libraries(bench_bezier PRIVATE castel::kernel castel::occt benchmark::benchmark castel_warnings)
