# libFuzzer targets (preset fuzz: clang, ASan + UBSan): the ASTERIX decoder, packet captures,
# the plots.csv
# reader, the YAML readers and the services' config readers. ctest -L fuzz runs each for a fixed number of inputs from its
# seeds and the regression inputs kept under regressions/ (crashes found, kept so they stay
# fixed); what it finds goes to the build tree, not the sources.
foreach(target asterix capture plots_csv config service_config)
  add_executable(radreg-fuzz-${target} fuzz_${target}.cpp)
  target_link_options(radreg-fuzz-${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# Every fuzzer, for tests/run.sh to build by one name.
add_custom_target(radreg-fuzzers)
foreach(target asterix capture plots_csv config service_config)
  add_dependencies(radreg-fuzzers radreg-fuzz-${target})
endforeach()
target_link_libraries(radreg-fuzz-asterix PRIVATE radreg_asterix)
target_link_libraries(radreg-fuzz-capture PRIVATE radreg_asterix)
target_link_libraries(radreg-fuzz-plots_csv PRIVATE radreg_sim)
target_link_libraries(radreg-fuzz-config PRIVATE radreg_sim radreg_config)
target_link_libraries(radreg-fuzz-service_config PRIVATE radreg_registrar_config
  radreg_site_config)

set(RADREG_FUZZ_RUNS 20000 CACHE STRING "inputs each fuzz test runs")
set(seeds_asterix ${CMAKE_CURRENT_SOURCE_DIR}/seeds/asterix)
set(seeds_capture ${CMAKE_CURRENT_SOURCE_DIR}/seeds/capture)
set(seeds_plots_csv ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plots_csv)
set(seeds_config ${PROJECT_SOURCE_DIR}/deploy/scenarios)
set(seeds_service_config
  ${PROJECT_SOURCE_DIR}/deploy/config:${CMAKE_CURRENT_SOURCE_DIR}/seeds/service_config)
foreach(target asterix capture plots_csv config service_config)
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:radreg-fuzz-${target}>
            ${RADREG_FUZZ_RUNS} ${CMAKE_CURRENT_BINARY_DIR}/${target}
            ${seeds_${target}} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
