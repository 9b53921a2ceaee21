add_library(radreg_engine
  src/app.cpp
  src/crlb.cpp
  src/geodesy.cpp
  src/information.cpp
  src/monte_carlo.cpp
  src/plot_check.cpp
  src/publication_policy.cpp
  src/registrar.cpp
  src/scenario.cpp
  src/shard.cpp
  src/site_gate.cpp
  src/site_model.cpp
  src/target_filter.cpp
  src/yaml_reader.cpp
)
target_include_directories(radreg_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(radreg_engine PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt spdlog::spdlog CLI11::CLI11 Threads::Threads
  ${GeographicLib_LIBRARIES})
