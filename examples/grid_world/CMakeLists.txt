# The grid world: a header library of its own (tandem_grid/), used by the grid-world tests,
# the mapf and simulate benchmarks and the tandem tool's plan/simulate commands.
add_library(tandem_grid_world INTERFACE)
target_include_directories(tandem_grid_world INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_grid_world INTERFACE tandem::tandem)
