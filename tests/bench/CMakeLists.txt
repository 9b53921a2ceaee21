add_executable(radreg-bench-engine engine_bench.cpp)
target_link_libraries(radreg-bench-engine PRIVATE radreg_core benchmark::benchmark fmt::fmt)

# A quick pass of every engine benchmark, so that a broken benchmark fails the tests; the
# figures come from running the binary itself (see the README).
add_test(NAME bench.engine.smoke
  COMMAND radreg-bench-engine --benchmark_min_time=0.01 --benchmark_filter=.)
set_tests_properties(bench.engine.smoke PROPERTIES LABELS integration TIMEOUT 300)

add_executable(radreg-bench e2e_bench.cpp)
target_link_libraries(radreg-bench PRIVATE radreg_dds radreg_sim CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
add_dependencies(radreg-bench radreg-registrar)
# A short pass so that a broken e2e benchmark fails the tests; the figures come from the default run.
add_test(NAME bench.e2e.smoke
  COMMAND radreg-bench e2e --json --plots 20000 --latency-seconds 0.5 --domain 70)
set_tests_properties(bench.e2e.smoke PROPERTIES LABELS integration TIMEOUT 120)
