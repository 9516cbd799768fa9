# Every public header compiles alone, and twice in one TU (Spot's includes.test idea):
# one generated TU per header, built at -O0 since only compiling matters.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/tandem/*.hpp)
list(FILTER public_headers EXCLUDE REGEX "/detail/")
set(header_sources "")
foreach(header IN LISTS public_headers)
  string(MAKE_C_IDENTIFIER ${header} id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${id}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(tandem_header_check OBJECT ${header_sources})
target_link_libraries(tandem_header_check PRIVATE tandem::tandem tandem_warnings)
target_compile_options(tandem_header_check PRIVATE -O0)
