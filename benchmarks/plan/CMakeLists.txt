tandem_add_benchmark(bench_plan main.cpp)
# Runs in the grid world (its executor, the trace checker): its headers and Boost.JSON.
target_include_directories(bench_plan PRIVATE ${PROJECT_SOURCE_DIR}/examples/grid_world)
find_package(Boost 1.81 REQUIRED COMPONENTS json)  # scenario traces (Boost.JSON, the library)
target_link_libraries(bench_plan PRIVATE Boost::json)
