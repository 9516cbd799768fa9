# The DFA construction benchmark: tandem in-process and whole-process beside MONA and Spot.
tandem_add_benchmark(bench_dfa main.cpp)
if(TARGET tandem_cli)
  target_compile_definitions(bench_dfa PRIVATE TANDEM_TOOL="$<TARGET_FILE:tandem_cli>")
  add_dependencies(bench_dfa tandem_cli)
endif()
