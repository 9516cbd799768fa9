# libFuzzer targets (configure with -DTANDEM_BUILD_FUZZERS=ON and CXX=clang++).
# Run: build/bin/parse_fuzzer -max_len=4096 -rss_limit_mb=4096 tests/fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TANDEM_BUILD_FUZZERS needs clang++ (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
endif()
add_executable(parse_fuzzer parse_fuzzer.cpp)
target_link_libraries(parse_fuzzer PRIVATE tandem::tandem tandem_warnings)
target_include_directories(parse_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(parse_fuzzer PRIVATE -g -O1 -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(parse_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
