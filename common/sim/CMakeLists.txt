# The simulation side: scenarios and their plots, the Monte Carlo through the engine, the
# Cramér-Rao bound, consistency statistics and the CSV formats radreg writes and replays.
add_library(radreg_sim STATIC
  src/aligned_bound.cpp
  src/crlb.cpp
  src/csv_formats.cpp
  src/monte_carlo.cpp
  src/plot_generator.cpp
  src/replay.cpp
  src/scenario.cpp
  src/scenario_file.cpp
  src/statistics.cpp
)
target_include_directories(radreg_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(radreg_sim PUBLIC radreg_core radreg_config PRIVATE fmt::fmt)
