find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One binary per label; every test carries its label so `ctest -L unit` etc. select a subset.
add_executable(radreg-unit-tests
  unit/config_test.cpp
  unit/filter_test.cpp
  unit/geodesy_test.cpp
  unit/observation_test.cpp
  unit/registrar_test.cpp
  unit/scenario_test.cpp
  unit/site_gate_test.cpp
)
target_link_libraries(radreg-unit-tests PRIVATE radreg_sim GTest::gtest_main)
target_compile_definitions(radreg-unit-tests PRIVATE
  RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(radreg-unit-tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(radreg-accuracy-tests accuracy/accuracy_test.cpp)
target_link_libraries(radreg-accuracy-tests PRIVATE radreg_sim GTest::gtest_main fmt::fmt)
target_compile_definitions(radreg-accuracy-tests PRIVATE
  RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(radreg-accuracy-tests PROPERTIES LABELS accuracy TIMEOUT 900
  DISCOVERY_TIMEOUT 60)

add_subdirectory(bench)

# The simulator's command line and outputs, end to end.
add_test(NAME sim.outputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/check_sim_outputs.sh $<TARGET_FILE:radreg-sim>
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/zhang2013.yaml ${CMAKE_CURRENT_BINARY_DIR}/sim-check)
set_tests_properties(sim.outputs PROPERTIES LABELS integration TIMEOUT 300)

# The distributed service on loopback; every test on its own DDS domain.
add_executable(radreg-test-publisher integration/bad_publisher.cpp)
target_link_libraries(radreg-test-publisher PRIVATE radreg_dds radreg_sim CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
set(RADREG_IT ${CMAKE_CURRENT_SOURCE_DIR}/integration)
set(RADREG_BIN ${CMAKE_BINARY_DIR}/bin)
function(radreg_integration name script domain)
  add_test(NAME integration.${name}
    COMMAND ${RADREG_IT}/${script} ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/it-${name} ${domain} ${ARGN})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 180)
endfunction()
radreg_integration(equivalence.relinearized equivalence.sh 61 relinearized)
radreg_integration(equivalence.paper equivalence.sh 62 paper)
radreg_integration(equivalence.qos_profiles equivalence.sh 66 relinearized
  ${PROJECT_SOURCE_DIR}/deploy/qos/radreg-qos.xml)
radreg_integration(start_orders start_orders.sh 63)
radreg_integration(bad_input bad_input.sh 64)
radreg_integration(signals_and_config signals_and_config.sh 65)
radreg_integration(csv_replay csv_replay.sh 68)
radreg_integration(three_sites three_sites.sh 69)
radreg_integration(netns netns.sh 67)
set_tests_properties(integration.netns PROPERTIES SKIP_RETURN_CODE 77)
