#pragma once
// The page's own files (services/web/page/), built into the executable so that a deployed
// radreg-web needs nothing beside it but Debian's libjs-chart.js and libjs-leaflet.

#include <string_view>

namespace radreg::web::page {

extern const std::string_view kIndexHtml;
extern const std::string_view kAppJs;
extern const std::string_view kStyleCss;

}  // namespace radreg::web::page
