#pragma once
// What a request to radreg-web's API may ask, checked before anything is served: a parameter
// the path does not take, a site no registrar reported or a number that is not one is a 400
// whose message names it, never a silent "everything".

#include <cstddef>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace radreg::web {

// A request's query parameters, as cpp-httplib decodes them.
using QueryParameters = std::multimap<std::string, std::string>;

// A request the API refuses (400); what() says which parameter and why.
class QueryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws QueryError for the first parameter of `params` that `path` does not take, or that is
// given more than once.
void check_parameters(const QueryParameters& params, std::string_view path,
                      std::initializer_list<std::string_view> allowed);

// /api/history?site=ID&limit=N
struct HistoryQuery {
  std::optional<std::string> site;   // only this site's entries in each estimate
  std::optional<std::size_t> limit;  // only the newest `limit` estimates (1..1000000)
};
HistoryQuery parse_history_query(const QueryParameters& params);

}  // namespace radreg::web
