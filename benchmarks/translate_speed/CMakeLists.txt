# Translation time per sentence: the offline translator over the development sets, mean,
# quantiles and the slowest sentences, first reading and repeated (issue 12: under 1 ms).
tandem_add_benchmark(bench_translate_speed main.cpp)
target_compile_definitions(bench_translate_speed PRIVATE
  TANDEM_NL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/nl/data")
