# The registrar: section of radreg-registrar's config file.
add_library(radreg_registrar_config STATIC registrar_service_config.cpp)
target_include_directories(radreg_registrar_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_registrar_config PUBLIC radreg_dds_config radreg_core radreg_config
  PRIVATE fmt::fmt)
if(NOT RADREG_WITH_DDS)
  return()
endif()

add_library(radreg_registrar_program STATIC bias_publisher.cpp change_log.cpp checkpoint_file.cpp
  engine_schedule.cpp failover.cpp fusion_service.cpp registrar_service.cpp role.cpp shard_link.cpp)
target_include_directories(radreg_registrar_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_registrar_program PUBLIC radreg_registrar_config radreg_dds radreg_app)
add_executable(radreg-registrar main.cpp)
target_link_libraries(radreg-registrar PRIVATE radreg_registrar_program)
