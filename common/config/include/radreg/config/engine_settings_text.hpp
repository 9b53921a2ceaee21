#pragma once
// The engine settings table (core/engine_settings.hpp) as people read it: the engine: section's
// keys with their defaults, units and what they do, for --help and docs/engine.md (which holds
// exactly engine_settings_markdown(), unit-tested).

#include <string>

namespace radreg::config {

// One line per file key: "  gate.probability = 0.999  the gate's ...".
std::string engine_settings_help();
// A Markdown table: | key | default | unit | what |.
std::string engine_settings_markdown();

}  // namespace radreg::config
