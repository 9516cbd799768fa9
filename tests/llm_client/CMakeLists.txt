# Every *_test.cpp here joins one executable for the stage; keep the files few and focused.
# The client needs Boost.JSON and OpenSSL, and lives in examples/llm_client.
file(GLOB llm_client_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(llm_client_test_sources)
  find_package(OpenSSL REQUIRED)
  find_package(Boost 1.81 REQUIRED COMPONENTS json)
  find_package(Threads REQUIRED)
  # cli_commands.cpp compiles the tool's translate and explain commands once for the files
  # that run them (cli_commands.hpp).
  tandem_add_test_suite(llm_client_tests ${llm_client_test_sources}
    ${CMAKE_CURRENT_SOURCE_DIR}/cli_commands.cpp)
  target_include_directories(llm_client_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(llm_client_tests PRIVATE Boost::json OpenSSL::SSL OpenSSL::Crypto
    Threads::Threads)
  # translate_cli_test.cpp runs `tandem translate --llm` with the client compiled in.
  target_compile_definitions(llm_client_tests PRIVATE TANDEM_HAS_LLM_CLIENT=1)
endif()
