# Translation accuracy: the offline translator on Lang2LTL (by meaning) and on the
# preference evaluation set of tests/nl/data.
tandem_add_benchmark(bench_translate main.cpp)
target_compile_definitions(bench_translate PRIVATE
  TANDEM_NL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/nl/data")
