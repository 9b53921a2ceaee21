add_executable(radreg-bench-engine engine_bench.cpp)
target_link_libraries(radreg-bench-engine PRIVATE radreg_core benchmark::benchmark fmt::fmt)

# A quick pass of every engine benchmark, so that a broken benchmark fails the tests; the
# figures come from running the binary itself (docs/measurements.md).
add_test(NAME bench.engine.smoke
  COMMAND radreg-bench-engine --benchmark_min_time=0.01 --benchmark_filter=.)
set_tests_properties(bench.engine.smoke PROPERTIES LABELS integration TIMEOUT 300)

