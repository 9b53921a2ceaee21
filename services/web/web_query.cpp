#include "web_query.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace radreg::web {

void check_parameters(const QueryParameters& params, std::string_view path,
                      std::initializer_list<std::string_view> allowed) {
  for (auto it = params.begin(); it != params.end(); it = params.upper_bound(it->first)) {
    const std::string& name = it->first;
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string takes;
      for (const auto a : allowed) takes += fmt::format("{}'{}'", takes.empty() ? "" : ", ", a);
      throw QueryError(fmt::format("{} takes no parameter '{}' ({})", path, name,
                                   takes.empty() ? "it takes none" : "it takes " + takes));
    }
    if (params.count(name) > 1)
      throw QueryError(fmt::format("{}: parameter '{}' given {} times, at most once", path, name,
                                   params.count(name)));
  }
}

HistoryQuery parse_history_query(const QueryParameters& params) {
  check_parameters(params, "/api/history", {"site", "limit"});
  HistoryQuery q;
  if (const auto s = params.find("site"); s != params.end()) {
    if (s->second.empty()) throw QueryError("/api/history: parameter 'site' is empty");
    q.site = s->second;
  }
  if (const auto l = params.find("limit"); l != params.end()) {
    const std::string& text = l->second;
    std::size_t n = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    constexpr std::size_t kMaxLimit = 1'000'000;
    if (text.empty() || error != std::errc{} || end != text.data() + text.size() || n < 1 ||
        n > kMaxLimit)
      throw QueryError(
          fmt::format("/api/history: parameter 'limit' is '{}', not a whole number from 1 to {}",
                      text, kMaxLimit));
    q.limit = n;
  }
  return q;
}

}  // namespace radreg::web
