# Every *_test.cpp here joins one executable for the stage; keep the files few and focused.
file(GLOB nl_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(nl_test_sources)
  tandem_add_test_suite(nl_tests ${nl_test_sources})
endif()
