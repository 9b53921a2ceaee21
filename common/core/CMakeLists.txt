# The engine: geodesy, the co-observation model, filters, fusion, plot checks, the Registrar
# pipeline, the site gate and the publication policy. Eigen, GeographicLib and a queue only:
# no YAML, no command line, no logging, no middleware.
add_library(radreg_core STATIC
  src/geodesy.cpp
  src/chi_square.cpp
  src/information.cpp
  src/observability.cpp
  src/plot_check.cpp
  src/publication_policy.cpp
  src/registrar.cpp
  src/registrar_config.cpp
  src/aligned_unit.cpp
  src/fused_filter.cpp
  src/fusion.cpp
  src/fusion_node.cpp
  src/group_information.cpp
  src/shard.cpp
  src/shard_checkpoint.cpp
  src/checkpoint.cpp
  src/registrar_checkpoint.cpp
  src/site_gate.cpp
  src/site_model.cpp
  src/target_filter.cpp
  src/worker_pool.cpp
)
target_include_directories(radreg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(radreg_core PUBLIC Eigen3::Eigen Threads::Threads ${GeographicLib_LIBRARIES})
