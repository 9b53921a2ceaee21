add_subdirectory(sim)

# Each service folder has its config library (its section of the YAML files) without Fast DDS:
# the executables use them, and the fuzz preset, which has no Fast DDS, fuzzes them. The DDS
# parts of the folders come only with RADREG_WITH_DDS.
find_package(OpenSSL 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
if(RADREG_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
endif()
add_subdirectory(dds)
add_subdirectory(registrar)
add_subdirectory(site)
if(RADREG_WITH_DDS)
  add_subdirectory(monitor)
  add_subdirectory(web)
endif()
