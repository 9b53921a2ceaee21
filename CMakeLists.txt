cmake_minimum_required(VERSION 3.25)
project(radreg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RADREG_WERROR "Treat warnings as errors" ON)
option(RADREG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# OFF: the engine, radreg-sim and their tests only, without Fast DDS.
option(RADREG_WITH_DDS "Build the Fast DDS services (radreg-site, -registrar, -monitor)" ON)
# ON (preset fuzz, clang): coverage for libFuzzer everywhere, and the fuzz targets of tests/fuzz.
option(RADREG_FUZZ "Build the libFuzzer targets (clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(RADREG_WERROR)
  add_compile_options(-Werror)
endif()
if(RADREG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RADREG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Packet captures of ASTERIX feeds (common/asterix's capture.hpp); Debian's libpcap-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET GLOBAL libpcap)

add_subdirectory(common)
add_subdirectory(services)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
