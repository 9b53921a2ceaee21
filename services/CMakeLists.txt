add_subdirectory(sim)

if(RADREG_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  # DDS-Security: the files are checked with OpenSSL and tinyxml2 before Fast DDS reads them.
  find_package(OpenSSL 3 REQUIRED)
  find_package(tinyxml2 REQUIRED)

  add_subdirectory(dds)
  add_subdirectory(registrar)
  add_subdirectory(site)
  add_subdirectory(monitor)
endif()
