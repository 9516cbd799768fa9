# Small programs to copy from; each is run as a smoke test so it cannot rot.
tandem_add_program(draw_dfa draw_dfa.cpp)
tandem_add_program(custom_cost custom_cost.cpp)
tandem_add_program(custom_world custom_world.cpp)
if(TANDEM_BUILD_TESTS)
  add_test(NAME "example: draw_dfa prints the DOT of a 5-state DFA" COMMAND draw_dfa)
  set_tests_properties("example: draw_dfa prints the DOT of a 5-state DFA" PROPERTIES
    PASS_REGULAR_EXPRESSION "draw_dfa: 5 states.*digraph")
  add_test(NAME "example: draw_dfa reports a bad formula" COMMAND draw_dfa "F(a &")
  set_tests_properties("example: draw_dfa reports a bad formula" PROPERTIES WILL_FAIL TRUE)
  add_test(NAME "example: custom_cost plans with a user's cost term" COMMAND custom_cost)
  set_tests_properties("example: custom_cost plans with a user's cost term" PROPERTIES
    PASS_REGULAR_EXPRESSION "accepted by the DFA: yes")
  add_test(NAME "example: custom_world plans on a user's World" COMMAND custom_world)
  set_tests_properties("example: custom_world plans on a user's World" PROPERTIES
    PASS_REGULAR_EXPRESSION "custom_world: makespan [0-9]")
endif()
