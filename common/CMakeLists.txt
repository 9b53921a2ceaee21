# Five libraries, each in the folder of its name, each depending only on those above it:
#   core    the engine (Eigen, GeographicLib, a queue)
#   asterix ASTERIX CAT048/CAT034 and the mapping of radar reports to plots (core's types)
#   config  YAML reading with located errors (yaml-cpp)
#   sim     scenarios, Monte Carlo, CRLB, CSV formats
#   app     what every executable shares: command line, logging, signals, exit codes
add_subdirectory(core)
add_subdirectory(asterix)
add_subdirectory(config)
add_subdirectory(sim)
add_subdirectory(app)
