# The site: section of radreg-site's config file (site.asterix included).
add_library(radreg_site_config STATIC site_config.cpp)
target_include_directories(radreg_site_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_site_config PUBLIC radreg_dds_config radreg_core radreg_config
  radreg_asterix PRIVATE fmt::fmt)
if(NOT RADREG_WITH_DDS)
  return()
endif()

add_library(radreg_site_program STATIC asterix_source.cpp plot_batcher.cpp plot_source.cpp
  site_program.cpp source_survey.cpp)
target_include_directories(radreg_site_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_site_program PUBLIC radreg_site_config radreg_dds radreg_sim radreg_asterix radreg_app)
add_executable(radreg-site main.cpp)
target_link_libraries(radreg-site PRIVATE radreg_site_program)
