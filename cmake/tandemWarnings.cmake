# Warnings and sanitizers for Tandem's own tests, examples and benchmarks only.
# Never exported: a consumer's flags are never touched.
add_library(tandem_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tandem_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Woverloaded-virtual)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # g++ 12 reports -Wrestrict on std::string concatenation at -O3 inside libstdc++'s own
    # char_traits (GCC bugs 105329 and 105651, fixed in 13): a false positive, not our code.
    target_compile_options(tandem_warnings INTERFACE -Wno-restrict)
  endif()
  if(TANDEM_WARNINGS_AS_ERRORS)
    target_compile_options(tandem_warnings INTERFACE -Werror)
  endif()
  if(TANDEM_SANITIZE)
    target_compile_options(tandem_warnings INTERFACE
      -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(tandem_warnings INTERFACE -fsanitize=address,undefined)
  endif()
endif()

# tandem_add_program(name source...): an example, tool or benchmark program in build/bin.
function(tandem_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tandem::tandem tandem_warnings)
endfunction()
