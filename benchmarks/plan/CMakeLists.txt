tandem_add_benchmark(bench_plan main.cpp)
