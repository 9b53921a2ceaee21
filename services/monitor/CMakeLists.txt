add_library(radreg_monitor_program STATIC monitor_program.cpp)
target_include_directories(radreg_monitor_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_monitor_program PUBLIC radreg_dds radreg_sim radreg_app
  nlohmann_json::nlohmann_json)
add_executable(radreg-monitor main.cpp)
target_link_libraries(radreg-monitor PRIVATE radreg_monitor_program)
