add_executable(radreg-site main.cpp plot_source.cpp site_config.cpp)
target_link_libraries(radreg-site PRIVATE radreg_dds)
