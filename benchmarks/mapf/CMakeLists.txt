tandem_add_benchmark(bench_mapf main.cpp)
target_include_directories(bench_mapf PRIVATE ${PROJECT_SOURCE_DIR}/examples/grid_world)
