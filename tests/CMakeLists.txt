find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One binary per label; every test carries its label so `ctest -L unit` etc. select a subset.
add_executable(radreg-unit-tests
  unit/csv_formats_test.cpp
  unit/config_test.cpp
  unit/engine_config_test.cpp
  unit/engine_settings_test.cpp
  unit/filter_test.cpp
  unit/adsb_accuracy_test.cpp
  unit/alignment_test.cpp
  unit/atmosphere_test.cpp
  unit/elevation_of_height_test.cpp
  unit/asterix_test.cpp
  unit/cat021_test.cpp
  unit/capture_test.cpp
  unit/checkpoint_test.cpp
  unit/gain_time_test.cpp
  unit/change_locator_test.cpp
  unit/gate_test.cpp
  unit/group_information_test.cpp
  unit/geodesy_test.cpp
  unit/mixed_network_test.cpp
  unit/observation_test.cpp
  unit/polar_conversion_test.cpp
  unit/publication_policy_test.cpp
  unit/radar_2d_test.cpp
  unit/real_network_test.cpp
  unit/registrar_test.cpp
  unit/scenario_test.cpp
  unit/shard_test.cpp
  unit/site_kind_test.cpp
  unit/startup_hold_test.cpp
)
# libpcap: the capture tests write their captures with its writer.
target_link_libraries(radreg-unit-tests PRIVATE radreg_sim radreg_asterix PkgConfig::PCAP
                                                GTest::gtest_main)
target_compile_definitions(radreg-unit-tests PRIVATE RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(radreg-unit-tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The layers stay layers: what each library's sources may include.
add_test(NAME layers.includes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.includes PROPERTIES LABELS unit)
# Every docs/… path, design.md § and Markdown link in the code and the docs resolves.
add_test(NAME docs.references
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_references.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.references PROPERTIES LABELS unit)
# idl/topics.txt, the one topic table, against the IDL, docs/service.md and make-pki.sh.
add_test(NAME docs.topics
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_topics.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.topics PROPERTIES LABELS unit)

add_executable(radreg-accuracy-tests accuracy/accuracy_test.cpp)
target_link_libraries(radreg-accuracy-tests PRIVATE radreg_sim GTest::gtest_main fmt::fmt)
target_compile_definitions(radreg-accuracy-tests PRIVATE
  RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Serial: each Monte Carlo uses every core, and the timing-sensitive live tests must not run
# beside one.
gtest_discover_tests(radreg-accuracy-tests PROPERTIES LABELS accuracy TIMEOUT 900 RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT 60)

add_subdirectory(bench)

# The simulator's command line and outputs, end to end.
add_test(NAME sim.outputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/check_sim_outputs.sh $<TARGET_FILE:radreg-sim>
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/zhang2013.yaml ${CMAKE_CURRENT_BINARY_DIR}/sim-check)
set_tests_properties(sim.outputs PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME sim.replay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/check_replay.sh $<TARGET_FILE:radreg-sim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sim-replay)
set_tests_properties(sim.replay PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME sim.replay_asterix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/check_replay_asterix.sh $<TARGET_FILE:radreg-sim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sim-replay-asterix)
set_tests_properties(sim.replay_asterix PROPERTIES LABELS integration TIMEOUT 300)

if(RADREG_FUZZ)
  add_subdirectory(fuzz)
endif()

if(NOT RADREG_WITH_DDS)
  return()
endif()

# The services' config readers (they link the DDS adapter for its dds: section).
find_package(OpenSSL 3 REQUIRED)  # web_auth_test encodes HTTP Basic credentials with it
add_executable(radreg-service-unit-tests unit/service_config_test.cpp
  unit/checkpoint_file_test.cpp unit/security_settings_test.cpp unit/plot_batcher_test.cpp
  unit/web_test.cpp unit/fusion_wire_test.cpp unit/participant_id_test.cpp
  unit/registrar_parts_test.cpp unit/service_sections_test.cpp unit/web_auth_test.cpp)
target_link_libraries(radreg-service-unit-tests PRIVATE radreg_registrar_program
  radreg_site_program radreg_web_program OpenSSL::Crypto GTest::gtest_main)
target_compile_definitions(radreg-service-unit-tests PRIVATE
  RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(radreg-service-unit-tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The typed readers and writers between two participants of one process. Fast DDS 2.9 itself
# deletes a statistics writer with the wrong type (ASan: new-delete-type-mismatch in
# RTPSWriter::~RTPSWriter of a StatisticsWriterImpl), so this binary alone runs with that one
# check off; every other sanitizer check stays on.
add_executable(radreg-dds-unit-tests unit/endpoints_test.cpp)
target_link_libraries(radreg-dds-unit-tests PRIVATE radreg_dds GTest::gtest_main)
gtest_discover_tests(radreg-dds-unit-tests
  PROPERTIES LABELS unit
             ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0"
  DISCOVERY_TIMEOUT 60)

# The distributed service on loopback. Each test claims a DDS domain that no other test run on
# this machine holds (tests/integration/lib.sh), so runs from two clones never talk.
add_executable(radreg-test-publisher integration/bad_publisher.cpp)
target_link_libraries(radreg-test-publisher PRIVATE radreg_dds radreg_sim CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
set(RADREG_IT ${CMAKE_CURRENT_SOURCE_DIR}/integration)
set(RADREG_BIN ${CMAKE_BINARY_DIR}/bin)
function(radreg_integration name script)
  add_test(NAME integration.${name}
    COMMAND ${RADREG_IT}/${script} ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/it-${name} ${ARGN})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 180)
endfunction()
radreg_integration(equivalence.relinearized equivalence.sh relinearized)
radreg_integration(equivalence.paper equivalence.sh paper)
radreg_integration(equivalence.qos_profiles equivalence.sh relinearized
  ${PROJECT_SOURCE_DIR}/deploy/qos/radreg-qos.xml)
radreg_integration(start_orders start_orders.sh)
radreg_integration(bad_input bad_input.sh)
radreg_integration(csv_replay csv_replay.sh)
radreg_integration(three_sites three_sites.sh)
radreg_integration(scan_rates scan_rates.sh)
radreg_integration(adsb adsb.sh)
radreg_integration(adsb_gain_time adsb.sh single-radar-adsb-gain-time.yaml
  range,azimuth,range_gain,time)
radreg_integration(drift drift.sh)
radreg_integration(site_restart site_restart.sh)
radreg_integration(registrar_kill registrar_kill.sh)
radreg_integration(batches batches.sh)
# The web view in headless Chromium (label web): puppeteer-core is installed once into the build.
add_test(NAME web.page
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/web.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/it-web ${CMAKE_BINARY_DIR}/web-node)
set_tests_properties(web.page PROPERTIES LABELS web TIMEOUT 300 RESOURCE_LOCK web-node)
# The same over HTTPS with tokens (web.tls, web.auth); after web.page, which installs puppeteer.
add_test(NAME web.secure
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/web_secure.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/it-web-secure ${CMAKE_BINARY_DIR}/web-node)
set_tests_properties(web.secure PROPERTIES LABELS web TIMEOUT 300 RESOURCE_LOCK web-node)
# integration.drift's change, marked on the page's charts in headless Chromium.
add_test(NAME web.changes
  COMMAND ${RADREG_IT}/drift.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/it-web-changes ${CMAKE_BINARY_DIR}/web-node)
set_tests_properties(web.changes PROPERTIES LABELS web TIMEOUT 300 RESOURCE_LOCK web-node)
radreg_integration(shards.2 shards.sh 2 plain)
radreg_integration(shards.4 shards.sh 4 plain)
radreg_integration(shards.kill shards.sh 2 kill)
radreg_integration(shards.missing shards.sh 2 stop)
radreg_integration(shards.fusion_failover fusion_failover.sh)
radreg_integration(registrar_checkpoint registrar_checkpoint.sh)
radreg_integration(failover failover.sh)
radreg_integration(late_site late_site.sh)
radreg_integration(asterix_replay asterix_replay.sh)
radreg_integration(asterix_replay_2d asterix_replay.sh atc-2d.yaml 0.25 R1 R2 R3 R4)
radreg_integration(asterix_replay_adsb asterix_replay.sh atc-2d-adsb.yaml 0.25 R1 R2 R3 R4
  ADSB)
radreg_integration(asterix_tshark asterix_tshark.sh)
radreg_integration(asterix_tshark_adsb asterix_tshark_adsb.sh)
radreg_integration(asterix_pcap asterix_pcap.sh)
radreg_integration(asterix_2d asterix_2d.sh)
radreg_integration(asterix_udp asterix_udp.sh)
radreg_integration(asterix_udp_adsb asterix_udp.sh atc-2d-adsb.yaml R1 R2 R3 R4 ADSB)
set_tests_properties(integration.asterix_udp integration.asterix_udp_adsb
  PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(integration.asterix_tshark integration.asterix_tshark_adsb
  PROPERTIES SKIP_RETURN_CODE 77)
radreg_integration(netns netns.sh)
set_tests_properties(integration.netns PROPERTIES SKIP_RETURN_CODE 77)
# deploy/docker/host-forwarding.sh on a namespace whose FORWARD policy is DROP.
radreg_integration(forward_policy forward_policy.sh)
set_tests_properties(integration.forward_policy PROPERTIES SKIP_RETURN_CODE 77)
# Links cut for 30 s each in network namespaces (label multihost, ~3 minutes).
add_test(NAME multihost.link_cuts
  COMMAND ${RADREG_IT}/link_cuts.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/it-link_cuts)
set_tests_properties(multihost.link_cuts PROPERTIES LABELS multihost TIMEOUT 420
  SKIP_RETURN_CODE 77)
# DDS-Security in a network namespace of its own: strangers refused, permissions held, the
# estimate unchanged and nothing readable on the wire (label security).
add_test(NAME security.topology
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security/security.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/security-topology)
set_tests_properties(security.topology PROPERTIES LABELS security TIMEOUT 300
  SKIP_RETURN_CODE 77)
# The compose topology in real containers (label compose, ~10 minutes from a cold image cache:
# it builds the image). Needs a Docker engine: started if none runs, skipped (77) if none can.
add_test(NAME compose.topology
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compose/compose.sh ${RADREG_BIN} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/compose-topology)
set_tests_properties(compose.topology PROPERTIES LABELS compose TIMEOUT 1800 RUN_SERIAL TRUE
  SKIP_RETURN_CODE 77)
foreach(program registrar site site-lingering monitor shard fusion web sim sim-dump)
  foreach(signal INT TERM)
    radreg_integration(signal.${program}.${signal} signals.sh ${program} ${signal})
  endforeach()
endforeach()
foreach(case registrar-epoch registrar-tolerance registrar-workers registrar-qos site-speed
             site-descriptor site-speed-flag monitor-key usage)
  radreg_integration(config.${case} config_errors.sh ${case})
endforeach()

add_subdirectory(bench/e2e)
