add_executable(radreg-monitor main.cpp bias_json.cpp)
target_link_libraries(radreg-monitor PRIVATE radreg_dds nlohmann_json::nlohmann_json)
