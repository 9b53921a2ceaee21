add_subdirectory(sim)

# The services' config readers (the dds:, registrar: and site: sections, DDS-Security's files
# checked with OpenSSL and tinyxml2) without Fast DDS: the executables use them, and the fuzz
# preset, which has no Fast DDS, fuzzes them.
find_package(OpenSSL 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
add_library(radreg_service_config STATIC
  dds/dds_config.cpp
  dds/security.cpp
  registrar/registrar_config.cpp
  site/site_config.cpp
)
target_include_directories(radreg_service_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/registrar ${CMAKE_CURRENT_SOURCE_DIR}/site)
target_link_libraries(radreg_service_config PUBLIC radreg_core radreg_config radreg_asterix
  CLI11::CLI11 PRIVATE fmt::fmt OpenSSL::Crypto tinyxml2::tinyxml2)

if(RADREG_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)

  add_subdirectory(dds)
  add_subdirectory(registrar)
  add_subdirectory(site)
  add_subdirectory(monitor)
  add_subdirectory(web)
endif()
