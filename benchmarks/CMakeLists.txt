# Benchmarks: plain programs that print a table beside the anchors they name.
# Never added to CTest: a speed claim is a table, not a timed test.
function(tandem_add_benchmark name)
  tandem_add_program(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TANDEM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()

file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS bench_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
