# One Catch2 executable per stage; Catch2's main is Debian's prebuilt libCatch2WithMain.a,
# so it is compiled once, never by us.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(TANDEM_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Public benchmark data (Lang2LTL, MovingAI maps); tests that need it skip when absent")

# The test suites compile with -O1 in an optimised build: a third less compile time than the
# build type's -O3 (tests/automata/to_dfa_test.cpp: 10.3 s against 15.8 s of CPU), and the
# same run time within 5 % (automata_tests 10.95 s against 10.58 s, ltl_tests 2.32 s against
# 2.15 s: the suites' time is in MONA and in the checks' loops). The tool, the examples and
# the benchmarks keep the build type's flags. Empty: the build type's flags for the tests too.
set(TANDEM_TESTS_OPTIMIZE "-O1" CACHE STRING
  "Optimisation flag of the test suites in Release and RelWithDebInfo builds (empty: the build type's)")

option(TANDEM_TESTS_UNITY_BUILD "Compile each test suite's files together, a batch at a time" ON)
set(TANDEM_TESTS_UNITY_BATCH 8 CACHE STRING "Test files a unity batch holds (0: a suite in one)")

# tandem_add_test_suite(name source...): one test executable, every TEST_CASE listed in CTest.
function(tandem_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tandem::tandem tandem_warnings Catch2::Catch2WithMain)
  if(TANDEM_TESTS_OPTIMIZE)
    target_compile_options(${name} PRIVATE
      $<$<CONFIG:Release,RelWithDebInfo>:${TANDEM_TESTS_OPTIMIZE}>)
    # GCC 12's -Wmaybe-uninitialized misreports std::optional members at -O1 (nl/detail/offline_*.hpp:
    # `next`, `trig`); the tool and the examples, built at -O3, keep the warning on the same code.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${name} PRIVATE
        $<$<CONFIG:Release,RelWithDebInfo>:-Wno-maybe-uninitialized>)
    endif()
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # Unity build: the files of a suite compile as one translation unit per batch, so the
  # library's inline code they all reach is compiled once a batch, not once a file (a test file
  # that calls the offline translator is 25 s of CPU at -O1, 22 s of it the library's code).
  # Each test file keeps its names in a namespace of its own (`namespace grammar_test {`).
  foreach(source IN LISTS ARGN)
    get_filename_component(stem ${source} NAME_WE)
    file(STRINGS ${source} opens REGEX "^namespace ${stem} {$")
    if(source MATCHES "_test\\.cpp$" AND NOT opens)
      message(FATAL_ERROR "${source}: a test file keeps its names in `namespace ${stem} {` "
        "(after the includes, closed on the last line), so that the unity build cannot mix "
        "them with another file's")
    endif()
  endforeach()
  if(TANDEM_TESTS_UNITY_BUILD)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON
      UNITY_BUILD_BATCH_SIZE ${TANDEM_TESTS_UNITY_BATCH})
  endif()
  target_compile_definitions(${name} PRIVATE
    TANDEM_SHARED_DATA="${TANDEM_SHARED_DATA}"
    TANDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # A test case whose oracle or data is absent exits with 77 under CTest (tests/support/skip.hpp):
  # CTest reports it as skipped, and CI fails on a skipped test.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600
    SKIP_RETURN_CODE 77 ENVIRONMENT TANDEM_CTEST=1)
endfunction()

option(TANDEM_HEADER_CHECKS "Compile every public header alone" ON)

foreach(stage IN ITEMS ltl automata plan nl grid_world llm_client demo link compile_fail readme)
  add_subdirectory(${stage})
endforeach()

if(TANDEM_HEADER_CHECKS)
  add_subdirectory(headers)
endif()

# Consumers: an installed package found with find_package, and a vendored add_subdirectory.
if(TANDEM_INSTALL AND NOT TANDEM_SANITIZE)
  set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/package-prefix)
  add_test(NAME "package: install the library"
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
  set_tests_properties("package: install the library" PROPERTIES FIXTURES_SETUP tandem_installed)
  # A consumer project in tests/<folder>, built and run by ctest: prints "consumer: task".
  function(tandem_add_consumer_test name folder)
    tandem_add_command_test(NAME "package: a consumer builds with ${name}"
      EXPECT "consumer: task"
      COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/${folder}
        ${CMAKE_CURRENT_BINARY_DIR}/${folder}-consumer --build-generator ${CMAKE_GENERATOR}
        --build-options ${ARGN} -DCMAKE_BUILD_TYPE=Release --test-command consumer)
  endfunction()
  tandem_add_consumer_test("find_package(tandem)" package -DCMAKE_PREFIX_PATH=${consumer_prefix})
  set_tests_properties("package: a consumer builds with find_package(tandem)" PROPERTIES
    FIXTURES_REQUIRED tandem_installed)
  tandem_add_consumer_test(add_subdirectory subproject -DTANDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR})
endif()
