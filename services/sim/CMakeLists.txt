add_library(radreg_sim_program STATIC asterix_export.cpp replay_program.cpp report.cpp
  sim_program.cpp)
target_include_directories(radreg_sim_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_sim_program PUBLIC radreg_sim radreg_asterix radreg_app
  PRIVATE nlohmann_json::nlohmann_json)
add_executable(radreg-sim main.cpp)
target_link_libraries(radreg-sim PRIVATE radreg_sim_program)
