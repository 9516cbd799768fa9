# Every ```cpp block of README.md is a complete program: each is compiled and run as a test,
# so the guide cannot drift from the library. (Semicolons and brackets are masked while the
# text passes through CMake lists.)
file(READ ${PROJECT_SOURCE_DIR}/README.md readme)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
string(REPLACE ";" "@SEMICOLON@" readme "${readme}")
string(REPLACE "[" "@LBRACKET@" readme "${readme}")
string(REPLACE "]" "@RBRACKET@" readme "${readme}")
string(REGEX MATCHALL "```cpp\n[^`]*```" blocks "${readme}")
set(SEMICOLON ";")
set(LBRACKET "[")
set(RBRACKET "]")
set(index 0)
foreach(block IN LISTS blocks)
  math(EXPR index "${index} + 1")
  string(REGEX REPLACE "^```cpp\n" "" block "${block}")
  string(REGEX REPLACE "```$" "" block "${block}")
  set(source ${CMAKE_CURRENT_BINARY_DIR}/readme_snippet_${index}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "${block}" @ONLY)
  add_executable(readme_snippet_${index} ${source})
  target_link_libraries(readme_snippet_${index} PRIVATE tandem::tandem tandem_warnings)
  set_target_properties(readme_snippet_${index} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME "readme: snippet ${index} compiles and runs" COMMAND readme_snippet_${index})
endforeach()
if(index EQUAL 0)
  message(FATAL_ERROR "README.md has no ```cpp snippet to compile")
endif()

# Every `$ build/bin/tandem ...` transcript in a plain code block of README.md is run from the
# source folder, and must print exactly the lines shown under it.
if(TANDEM_BUILD_EXAMPLES)
  add_executable(readme_transcripts transcripts.cpp)
  target_link_libraries(readme_transcripts PRIVATE tandem_warnings)
  target_compile_features(readme_transcripts PRIVATE cxx_std_20)
  set_target_properties(readme_transcripts PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME "readme: every tandem transcript prints what it shows"
    COMMAND readme_transcripts ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:tandem_cli>
      ${PROJECT_SOURCE_DIR})
endif()
