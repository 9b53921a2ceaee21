add_executable(radreg-sim main.cpp report.cpp)
target_link_libraries(radreg-sim PRIVATE radreg_engine nlohmann_json::nlohmann_json)
