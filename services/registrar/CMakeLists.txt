add_executable(radreg-registrar main.cpp registrar_config.cpp registrar_service.cpp)
target_link_libraries(radreg-registrar PRIVATE radreg_dds)
