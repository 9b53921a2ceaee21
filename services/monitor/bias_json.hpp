#pragma once
// BiasEstimate and RegistrarStatus as JSON, with the IDL's field names.

#include <nlohmann/json.hpp>

#include "radreg.h"

namespace radreg::monitor {

nlohmann::json to_json(const radreg::BiasEstimate& b);
nlohmann::json to_json(const radreg::RegistrarStatus& s);

}  // namespace radreg::monitor
