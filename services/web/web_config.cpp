#include "web_config.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "dds/dds_config.hpp"

namespace radreg::web {

std::pair<std::string, int> split_listen(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == listen.size())
    throw std::invalid_argument("'" + listen + "' must be ADDRESS:PORT, e.g. 127.0.0.1:8080");
  const std::string port_text = listen.substr(colon + 1);
  if (port_text.find_first_not_of("0123456789") != std::string::npos || port_text.size() > 5)
    throw std::invalid_argument("'" + listen + "': the port must be a number in 1..65535");
  const int port = std::stoi(port_text);
  if (port < 1 || port > 65535)
    throw std::invalid_argument("'" + listen + "': the port must be a number in 1..65535");
  std::string address = listen.substr(0, colon);
  if (address.size() > 2 && address.front() == '[' && address.back() == ']')
    address = address.substr(1, address.size() - 2);
  return {address, port};
}

bool is_loopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

WebConfig load_web_config(const std::string& path) {
  return parse_web_config(config::YamlField::load_file(path));
}

WebConfig parse_web_config(const config::YamlField& root) {
  root.only_keys({"version", "dds", "web"});
  // Optional here: a display's config of the monitor (dds: only) serves as well.
  if (auto v = root.optional("version")) v->integer_in(1, 1);
  WebConfig c;
  c.dds = dds::parse_dds_settings(root);
  if (auto w = root.optional("web")) {
    w->only_keys({"listen", "history_epochs", "no_data_after_s", "coverage_radius_km",
                  "max_streams", "javascript_dir", "tls", "auth"});
    if (auto f = w->optional("listen")) {
      c.listen = f->text();
      try {
        split_listen(c.listen);
      } catch (const std::invalid_argument& e) {
        f->fail_value(e.what());
      }
    }
    if (auto f = w->optional("history_epochs"))
      c.history_epochs = static_cast<int>(f->integer_in(10, 1'000'000));
    if (auto f = w->optional("no_data_after_s"))
      c.no_data_after_s = f->number_in(0.5, 3600, "0.5 to 3600 s");
    if (auto f = w->optional("coverage_radius_km"))
      c.coverage_radius_km = f->number_in(1, 2000, "1 to 2000 km");
    if (auto f = w->optional("max_streams"))
      c.max_streams = static_cast<int>(f->integer_in(1, 1000));
    if (auto f = w->optional("javascript_dir")) c.javascript_dir = f->path_relative_to_file();
    if (auto t = w->optional("tls")) {
      t->only_keys({"certificate", "key"});
      WebConfig::Tls tls;
      tls.certificate = (*t)["certificate"].existing_file_relative_to_file();
      tls.key = (*t)["key"].existing_file_relative_to_file();
      c.tls = tls;
    }
    if (auto a = w->optional("auth")) {
      a->only_keys({"tokens_file"});
      c.tokens_file = (*a)["tokens_file"].existing_file_relative_to_file();
    }
  }
  return c;
}

}  // namespace radreg::web
