# The demo end to end: `tandem demo` runs offline, and its trace passes the same checks as
# every trace (the grid world's independent checker, tests/grid_world/trace_checker.hpp).
add_executable(demo_trace_check demo_trace_check.cpp)
find_package(Boost 1.81 REQUIRED COMPONENTS json)  # the trace is JSON (Boost.JSON, the library)
target_link_libraries(demo_trace_check PRIVATE tandem::tandem tandem_warnings Boost::json)
target_include_directories(demo_trace_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(demo_trace_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${PROJECT_BINARY_DIR}/tests)

if(TANDEM_BUILD_EXAMPLES)
  set(demo_out ${CMAKE_CURRENT_BINARY_DIR}/demo-out)
  tandem_add_command_test(NAME "demo: tandem demo runs end to end"
    EXPECT "the task is accomplished at step [0-9]+.*saving:"
    COMMAND $<TARGET_FILE:tandem_cli> demo --out ${demo_out})
  set_tests_properties("demo: tandem demo runs end to end" PROPERTIES
    FIXTURES_SETUP tandem_demo_out TIMEOUT 600)
  tandem_add_command_test(NAME "demo: its trace passes the trace checks"
    EXPECT "demo_trace_check: ok" COMMAND demo_trace_check ${demo_out})
  set_tests_properties("demo: its trace passes the trace checks" PROPERTIES
    FIXTURES_REQUIRED tandem_demo_out)
  # The animation and the report in a real browser (grid-world issue): no console error, and
  # a screenshot of the map (look at it: build/tests/demo/*.png).
  foreach(page IN ITEMS run report)
    tandem_add_command_test(NAME "demo: ${page}.html loads in headless Chromium"
      EXPECT "no console message" SKIP_EXIT 77
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_html_in_chromium.sh ${demo_out}/${page}.html
        ${CMAKE_CURRENT_BINARY_DIR}/${page}.png)
    set_tests_properties("demo: ${page}.html loads in headless Chromium" PROPERTIES
      FIXTURES_REQUIRED tandem_demo_out RUN_SERIAL TRUE)
  endforeach()
  tandem_add_command_test(NAME "demo: --help" EXPECT "usage: tandem demo"
    COMMAND $<TARGET_FILE:tandem_cli> demo --help)
  tandem_add_command_test(NAME "demo: a bad --robots is a usage error" EXIT 2
    EXPECT "--robots must be a whole number from 1 to 6" COMMAND $<TARGET_FILE:tandem_cli> demo --robots 0)
endif()

# The demo's parts: the report page's escaped slots, running Graphviz without a shell.
tandem_add_test_suite(demo_tests demo_parts_test.cpp)
target_include_directories(demo_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples
  ${PROJECT_SOURCE_DIR}/examples/grid_world)
target_link_libraries(demo_tests PRIVATE Boost::json)
