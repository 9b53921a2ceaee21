# The engine, in folders by concern, each with its public headers (include/radreg/core/) beside
# its sources (src/). A folder uses only the ones above it in this list (check_layers.sh):
#   base        plots, sites and their checks, hashing, the checkpoint record
#   geometry    geodesy (eq. 1-5) and the co-observation model (eq. 6-8)
#   estimation  information, per-target filters (eq. 9), the gate, drift, observability, and
#               what the engine estimates (epoch_estimate.hpp)
#   settings    the engine's settings (RegistrarConfig), their table (engine_settings.hpp) and
#               their checks
#   fusion      the fusion of parts into the estimate (eq. 10-11), and the fusion node
#   pipeline    the Registrar: plots to epochs, worker partitions, time alignment, the startup
#               hold, the publication policy and the Registrar's checkpoint
# Eigen, GeographicLib and a queue only: no YAML, no command line, no logging, no middleware.
set(radreg_core_concerns base geometry estimation settings fusion pipeline)

add_library(radreg_core STATIC
  base/src/adsb_accuracy.cpp
  base/src/checkpoint.cpp
  base/src/plot_check.cpp
  base/src/site_kind.cpp
  base/src/value_text.cpp
  geometry/src/atmosphere.cpp
  geometry/src/elevation_of_height.cpp
  geometry/src/geodesy.cpp
  geometry/src/observation.cpp
  geometry/src/site_model.cpp
  estimation/src/change_locator.cpp
  estimation/src/chi_square.cpp
  estimation/src/fused_filter.cpp
  estimation/src/group_information.cpp
  estimation/src/information.cpp
  estimation/src/observability.cpp
  estimation/src/target_filter.cpp
  settings/src/engine_settings.cpp
  settings/src/registrar_config.cpp
  fusion/src/fusion.cpp
  fusion/src/fusion_node.cpp
  fusion/src/fusion_records.cpp
  pipeline/src/aligned_unit.cpp
  pipeline/src/publication_policy.cpp
  pipeline/src/registrar.cpp
  pipeline/src/registrar_checkpoint.cpp
  pipeline/src/startup_hold.cpp
  pipeline/src/track_history.cpp
  pipeline/src/target_partition.cpp
  pipeline/src/target_partition_checkpoint.cpp
  pipeline/src/worker_pool.cpp
)
foreach(concern IN LISTS radreg_core_concerns)
  target_include_directories(radreg_core
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/src)
endforeach()
target_include_directories(radreg_core PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(radreg_core PUBLIC Eigen3::Eigen Threads::Threads ${GeographicLib_LIBRARIES})
