# benchmarks (Google Benchmark); each area adds its own file
