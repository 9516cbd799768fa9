# libFuzzer targets (configure with -DTANDEM_BUILD_FUZZERS=ON and CXX=clang++).
# Run: mkdir -p work && build/bin/parse_fuzzer -max_len=4096 -rss_limit_mb=4096 work tests/fuzz/corpus
# (libFuzzer writes new inputs into the first directory: keep the seed corpus second)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TANDEM_BUILD_FUZZERS needs clang++ (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
endif()
# tandem_add_fuzzer(name): name.cpp as a libFuzzer program under ASan and UBSan.
function(tandem_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tandem::tandem tandem_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE -g -O1 -fno-omit-frame-pointer
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

tandem_add_fuzzer(parse_fuzzer)

# A short seeded run as a CTest test (for CI): fixed seed, bounded runs, the seed corpus.
if(TANDEM_BUILD_TESTS)
  enable_testing()
  # New inputs go to the first directory (in the build tree); the seed corpus stays as is.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  add_test(NAME parse_fuzzer_smoke
    COMMAND parse_fuzzer -seed=1 -runs=20000 -max_len=4096 -rss_limit_mb=4096
            ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(parse_fuzzer_smoke PROPERTIES TIMEOUT 300)
endif()

# The offline translator's fuzzer (commands and preferences over three vocabularies).
# Run: mkdir -p work && build/bin/translate_fuzzer -max_len=2048 work tests/fuzz/translate_corpus
tandem_add_fuzzer(translate_fuzzer)
