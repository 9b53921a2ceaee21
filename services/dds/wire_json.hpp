#pragma once
// BiasEstimate, RegistrarStatus and SiteDescriptor as JSON, with the IDL's field names (the
// monitor's --json and radreg-web's API).

#include <nlohmann/json.hpp>

#include "radreg.h"

namespace radreg::dds {

nlohmann::json to_json(const radreg::BiasEstimate& b);
nlohmann::json to_json(const radreg::BiasChangeReport& c);
nlohmann::json to_json(const radreg::RegistrarStatus& s);
nlohmann::json to_json(const radreg::SiteDescriptor& d);

}  // namespace radreg::dds
