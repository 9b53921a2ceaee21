add_executable(radreg-bench e2e_bench.cpp bench_support.cpp capacity_bench.cpp
  capacity_network.cpp)
target_link_libraries(radreg-bench PRIVATE radreg_dds radreg_sim CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_definitions(radreg-bench PRIVATE RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(radreg-bench radreg-registrar)
# A short pass so that a broken e2e benchmark fails the tests; the figures come from the default
# run (docs/measurements.md).
add_test(NAME bench.e2e.smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/with_domain.sh ${CMAKE_CURRENT_BINARY_DIR}/smoke
          $<TARGET_FILE:radreg-bench> e2e --json --plots 20000 --latency-seconds 0.5
          --batch 1,64 --domain @DOMAIN@ --service-domain @DOMAIN2@)
set_tests_properties(bench.e2e.smoke PROPERTIES LABELS integration TIMEOUT 120)
# The same with --secure (label security): a broken secure path fails the tests too.
add_test(NAME bench.e2e.secure_smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/with_domain.sh ${CMAKE_CURRENT_BINARY_DIR}/smoke
          $<TARGET_FILE:radreg-bench> e2e --json --secure --plots 5000 --latency-seconds 0.5
          --rate 2000 --domain @DOMAIN@ --service-domain @DOMAIN2@ --secure-domain @DOMAIN3@
          --secure-service-domain @DOMAIN4@)
set_tests_properties(bench.e2e.secure_smoke PROPERTIES LABELS security TIMEOUT 180)
# A small network briefly: a broken capacity benchmark fails the tests.
add_test(NAME bench.capacity.smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/with_domain.sh ${CMAKE_CURRENT_BINARY_DIR}/smoke
          $<TARGET_FILE:radreg-bench> capacity --json --sites 4 --targets 200 --seconds 8
          --warmup-s 3 --shards 0,2 --domain @DOMAIN@)
set_tests_properties(bench.capacity.smoke PROPERTIES LABELS integration TIMEOUT 120)
