tandem_add_benchmark(bench_parse main.cpp)
