# The OpenAI-compatible LLM client (Boost.Beast, OpenSSL, Boost.JSON) and its example.
find_package(OpenSSL REQUIRED)
find_package(Boost 1.81 REQUIRED COMPONENTS json)

# Link this to use "llm_client/openai_client.hpp" (e.g. the tandem tool's `translate --llm`).
add_library(tandem_llm_client INTERFACE)
target_include_directories(tandem_llm_client INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(tandem_llm_client INTERFACE tandem::tandem Boost::json OpenSSL::SSL
  OpenSSL::Crypto)
target_compile_definitions(tandem_llm_client INTERFACE TANDEM_HAS_LLM_CLIENT=1)

tandem_add_program(llm_translate main.cpp)
target_link_libraries(llm_translate PRIVATE tandem_llm_client)
add_test(NAME llm_translate_help COMMAND llm_translate --help)
set_tests_properties(llm_translate_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: llm_translate")
