# What every executable shares: the Program shape, the command line, logging, signals and exit
# codes.
configure_file(include/radreg/app/version.hpp.in
  ${CMAKE_BINARY_DIR}/generated/radreg/app/version.hpp @ONLY)
add_library(radreg_app STATIC src/program.cpp)
target_include_directories(radreg_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(radreg_app PUBLIC radreg_config CLI11::CLI11 spdlog::spdlog fmt::fmt
  Threads::Threads)
