#include "radreg/config/engine_settings_text.hpp"

#include <algorithm>
#include <cstddef>

#include "radreg/config/section_table.hpp"
#include "radreg/core/engine_settings.hpp"

namespace radreg::config {

std::string engine_settings_help() {
  const core::RegistrarConfig defaults;
  std::size_t width = 0;
  for (const core::EngineSetting& s : core::engine_settings())
    width = std::max(width, s.key.size());
  std::string out = "engine: section keys (default; unit), docs/engine.md:\n";
  for (const core::EngineSetting& s : core::engine_settings()) {
    if (!s.key.empty())
      out += key_help_row(s.key, core::setting_text(s, defaults), s.unit, s.doc, width);
  }
  return out;
}

std::string engine_settings_markdown() {
  const core::RegistrarConfig defaults;
  std::string out = kKeyTableHeader;
  for (const core::EngineSetting& s : core::engine_settings()) {
    if (!s.key.empty()) out += key_table_row(s.key, core::setting_text(s, defaults), s.unit, s.doc);
  }
  return out;
}

}  // namespace radreg::config
