# The tandem tool: build/bin/tandem (the target is tandem_cli; `tandem` is the library).
tandem_add_program(tandem_cli main.cpp)
target_include_directories(tandem_cli PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/examples/cli)
set_target_properties(tandem_cli PROPERTIES OUTPUT_NAME tandem
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# `tandem translate --llm URL` and `tandem demo --llm URL` talk to a model server through the
# HTTP adapter of examples/llm_client (OpenSSL, Boost.JSON) when it is built.
if(TARGET tandem_llm_client)
  target_link_libraries(tandem_cli PRIVATE tandem_llm_client)
endif()
