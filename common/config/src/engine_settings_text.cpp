#include "radreg/config/engine_settings_text.hpp"

#include <algorithm>
#include <cstddef>

#include "radreg/core/engine_settings.hpp"

namespace radreg::config {

std::string engine_settings_help() {
  const core::RegistrarConfig defaults;
  std::size_t width = 0;
  for (const core::EngineSetting& s : core::engine_settings())
    width = std::max(width, s.key.size());
  std::string out = "engine: section keys (default; unit), docs/engine.md:\n";
  for (const core::EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    // Appended piece by piece: gcc 12 sees a false overlap in "  " + std::string (-Wrestrict).
    std::string line(2, ' ');
    line.append(s.key);
    line.resize(width + 4, ' ');
    line.append(core::setting_text(s, defaults));
    if (!s.unit.empty()) line.append(" ").append(s.unit);
    out.append(line).append("\n      ").append(s.doc).append("\n");
  }
  return out;
}

std::string engine_settings_markdown() {
  const core::RegistrarConfig defaults;
  std::string out = "| key | default | unit | what |\n|---|---|---|---|\n";
  for (const core::EngineSetting& s : core::engine_settings()) {
    if (s.key.empty()) continue;
    out.append("| `").append(s.key).append("` | `").append(core::setting_text(s, defaults));
    out.append("` | ").append(s.unit).append(" | ").append(s.doc).append(" |\n");
  }
  return out;
}

}  // namespace radreg::config
