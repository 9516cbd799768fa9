# Every *_test.cpp here joins one executable for the stage; keep the files few and focused.
file(GLOB automata_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(automata_test_sources)
  tandem_add_test_suite(automata_tests ${automata_test_sources})
endif()
