# One Catch2 executable per stage; Catch2's main is Debian's prebuilt libCatch2WithMain.a,
# so it is compiled once, never by us.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(TANDEM_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Public benchmark data (Lang2LTL, MovingAI maps); tests that need it skip when absent")

# tandem_add_test_suite(name source...): one test executable, every TEST_CASE listed in CTest.
function(tandem_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tandem::tandem tandem_warnings Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TANDEM_SHARED_DATA="${TANDEM_SHARED_DATA}"
    TANDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

foreach(stage IN ITEMS ltl automata plan nl grid_world llm_client headers link static)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
