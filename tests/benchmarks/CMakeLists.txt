# benchmarks: see engine_step_bench.cpp
