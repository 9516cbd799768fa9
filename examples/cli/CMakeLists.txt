# The tandem tool: build/bin/tandem (the target is tandem_cli; `tandem` is the library).
tandem_add_program(tandem_cli main.cpp)
target_include_directories(tandem_cli PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/examples/cli)
set_target_properties(tandem_cli PROPERTIES OUTPUT_NAME tandem
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
