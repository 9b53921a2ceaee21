// libFuzzer target: any bytes as a plots.csv (the CSV replay input). Bad input must end in a
// config::ConfigError naming the line and column, never in a crash or another exception.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "radreg/config/yaml_field.hpp"
#include "radreg/sim/csv_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/radreg-fuzz-plots-" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)radreg::sim::read_all_plots_csv(path);
  } catch (const radreg::config::ConfigError&) {
  }
  return 0;
}
