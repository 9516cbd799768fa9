# Translation accuracy: the offline translator on Lang2LTL (by meaning) and on the
# preference evaluation set of tests/nl/data.
tandem_add_benchmark(bench_translate main.cpp)
target_compile_definitions(bench_translate PRIVATE
  TANDEM_NL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/nl/data")
# With the LLM client example built, `--llm URL` scores an OpenAI-compatible server too.
if(TARGET tandem_llm_client)
  target_link_libraries(bench_translate PRIVATE tandem_llm_client)
endif()
