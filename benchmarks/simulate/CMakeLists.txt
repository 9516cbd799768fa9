tandem_add_benchmark(bench_simulate main.cpp)
target_include_directories(bench_simulate PRIVATE ${PROJECT_SOURCE_DIR}/examples/grid_world)
