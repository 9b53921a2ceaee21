#include "web_service.hpp"
#include "radreg/app/version.hpp"
#include "radreg/app/wall_clock.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dds/qos.hpp"
#include "dds/wire_json.hpp"
#include "radreg.h"
#include "web_page.hpp"
#include "web_query.hpp"

namespace radreg::web {

WebService::WebService(const WebConfig& config)
    : config_(config), state_(static_cast<std::size_t>(config.history_epochs)) {
  participant_ = std::make_unique<dds::Participant>(config_.dds, "radreg-web");
  listener_ = std::make_unique<dds::WakeListener>(wake_);
  bias_reader_ =
      participant_->open_reader<radreg::BiasEstimate>(dds::bias_reader_qos(16), listener_.get());
  status_reader_ =
      participant_->open_reader<radreg::RegistrarStatus>(dds::status_reader_qos(), listener_.get());
  // The map's sites and the per-target counter are worth having, not needing: a display
  // identity whose permissions lack them still serves the estimate.
  try {
    sites_reader_ =
        participant_->open_reader<radreg::SiteDescriptor>(dds::sites_reader_qos(), listener_.get());
    target_reader_ = participant_->open_reader<radreg::TargetBias>(dds::target_bias_reader_qos(),
                                                                   listener_.get());
    // No listener: read with the rest, at most every 200 ms.
    plots_reader_ = participant_->open_reader<radreg::Plot>(dds::plots_display_reader_qos(4096));
    batches_reader_ =
        participant_->open_reader<radreg::PlotBatch>(dds::plots_display_reader_qos(256));
  } catch (const dds::DdsError& e) {
    if (!participant_->secure()) throw;
    spdlog::warn(
        "{}: the map will lack sites or targets (this identity may not read radreg/sites, "
        "radreg/plots)",
        e.what());
  }
  if (config_.tls) {
    auto tls = std::make_unique<httplib::SSLServer>(config_.tls->certificate.c_str(),
                                                    config_.tls->key.c_str());
    if (!tls->is_valid()) {
      throw std::runtime_error("web.tls: cannot use certificate " + config_.tls->certificate +
                               " with key " + config_.tls->key +
                               " (not PEM, or the key is not the certificate's)");
    }
    server_ = std::move(tls);
  } else {
    server_ = std::make_unique<httplib::Server>();
  }
  if (!config_.tokens_file.empty()) {
    tokens_ = std::make_unique<TokenList>(TokenList::load(config_.tokens_file));
    spdlog::info("web.auth: {} token(s) from {}; every path but /healthz wants one",
                 tokens_->size(), config_.tokens_file);
  }
  // Each live page holds a thread while it is open: the pool has room for every stream
  // allowed and for the ordinary requests beside them.
  const int threads = config_.max_streams + 8;
  server_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_->set_read_timeout(5, 0);
  server_->set_write_timeout(5, 0);
  server_->set_keep_alive_timeout(5);
  server_->set_payload_max_length(64 * 1024);
  routes();
  const auto [address, port] = split_listen(config_.listen);
  if (!is_loopback(address) && (!config_.tls || !tokens_)) {
    spdlog::warn(
        "radreg-web listens on {} without {}: anyone who reaches the port reads every radar's "
        "bias and the targets (web.tls, web.auth in docs/operations.md)",
        config_.listen,
        !config_.tls && !tokens_ ? "TLS and authentication"
        : !config_.tls           ? "TLS (tokens travel in clear)"
                                 : "authentication");
  }
  if (!server_->bind_to_port(address, port)) {
    throw std::runtime_error("cannot listen on " + config_.listen +
                             " (in use, or not an address of this host)");
  }
}

WebService::~WebService() {
  stop();
  if (http_thread_.joinable()) http_thread_.join();
  // The listeners detached before the queue they fill goes away.
  bias_reader_ = {};
  status_reader_ = {};
  sites_reader_ = {};
  target_reader_ = {};
  participant_.reset();
}

void WebService::stop() {
  Program::stop();
  stopping_ = true;
  state_.close();  // live streams end at once
  if (server_) server_->stop();
  wake_.enqueue(1);
}

namespace {

// The paths radreg-web serves (besides the mount point /js/): another method on one of them is
// a 405, on anything else a 404.
constexpr const char* kPaths[] = {"/",
                                  "/app.js",
                                  "/style.css",
                                  "/api/bias",
                                  "/api/history",
                                  "/api/overview",
                                  "/api/targets",
                                  "/api/events",
                                  "/metrics",
                                  "/healthz"};

bool served(const std::string& path) {
  if (path.rfind("/js/", 0) == 0) return true;
  for (const char* p : kPaths)
    if (path == p) return true;
  return false;
}

void refuse(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(nlohmann::json{{"error", why}, {"status", status}}.dump(), "application/json");
}

}  // namespace

void WebService::routes() {
  auto& s = *server_;
  const auto json = [](httplib::Response& res, const nlohmann::json& j) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(j.dump(), "application/json");
  };
  // Every GET (and HEAD, which cpp-httplib routes to the GET handlers) is checked for
  // parameters its path does not take before it is served.
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    // Credentials first, for every path but /healthz: a stranger learns nothing of what is
    // served, not even which paths exist.
    if (tokens_ && req.path != "/healthz") {
      switch (tokens_->check(req.get_header_value("Authorization"))) {
        case AccessVerdict::allowed:
          break;
        case AccessVerdict::no_credentials:
          refused_no_credentials_.fetch_add(1);
          res.set_header("WWW-Authenticate", "Basic realm=\"radreg\", charset=\"UTF-8\"");
          refuse(res, 401, "unauthorized");
          return httplib::Server::HandlerResponse::Handled;
        case AccessVerdict::bad_credentials:
          refused_bad_credentials_.fetch_add(1);
          refuse(res, 403, "forbidden");
          return httplib::Server::HandlerResponse::Handled;
      }
    }
    if (req.method != "GET" && req.method != "HEAD") {
      // Answered here, before any body is read: the same answer whatever the body.
      if (!served(req.path)) {
        refuse(res, 404, "no such path");
        return httplib::Server::HandlerResponse::Handled;
      }
      res.set_header("Allow", "GET, HEAD");
      refuse(res, 405, req.method + " " + req.path + ": radreg-web only reads (GET, HEAD)");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.path == "/api/history" || req.path.rfind("/js/", 0) == 0)
      return httplib::Server::HandlerResponse::Unhandled;  // checked by their handlers
    if (!served(req.path)) return httplib::Server::HandlerResponse::Unhandled;
    try {
      check_parameters(req.params, req.path, {});
    } catch (const QueryError& e) {
      refuse(res, 400, e.what());
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(page::kIndexHtml), "text/html; charset=utf-8");
  });
  s.Get("/app.js", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(page::kAppJs), "text/javascript; charset=utf-8");
  });
  s.Get("/style.css", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(page::kStyleCss), "text/css; charset=utf-8");
  });
  s.Get("/api/bias", [this, json](const httplib::Request&, httplib::Response& res) {
    const nlohmann::json b = state_.bias();
    if (b.is_null()) {
      res.status = 404;
      json(res, {{"error", "no BiasEstimate received yet"}});
      return;
    }
    json(res, b);
  });
  s.Get("/api/history", [this, json](const httplib::Request& req, httplib::Response& res) {
    HistoryQuery q;
    try {
      q = parse_history_query(req.params);
    } catch (const QueryError& e) {
      refuse(res, 400, e.what());
      return;
    }
    if (q.site) {
      const auto ids = state_.site_ids();
      if (std::find(ids.begin(), ids.end(), *q.site) == ids.end()) {
        std::string known;
        for (const auto& id : ids) known += (known.empty() ? "" : ", ") + id;
        refuse(res, 400,
               "/api/history: no site '" + *q.site +
                   "' (known: " + (known.empty() ? "none yet" : known) + ")");
        return;
      }
    }
    json(res, state_.history(q.site, q.limit));
  });
  s.Get("/api/overview", [this, json](const httplib::Request&, httplib::Response& res) {
    nlohmann::json o = state_.overview(app::wall_clock_ns());
    o["no_data_after_s"] = config_.no_data_after_s;
    o["coverage_radius_km"] = config_.coverage_radius_km;
    json(res, o);
  });
  s.Get("/api/targets", [this, json](const httplib::Request&, httplib::Response& res) {
    json(res, state_.targets(app::wall_clock_ns()));
  });
  s.Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    const WebState::ServerCounts counts{streams_.load(), refused_no_credentials_.load(),
                                        refused_bad_credentials_.load()};
    res.set_content(state_.metrics(counts, radreg::kVersion),
                    "text/plain; version=0.0.4; charset=utf-8");
  });
  // For a load balancer or an orchestrator's probe: public, says only that the process serves.
  s.Get("/healthz", [](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content("ok\n", "text/plain");
  });
  // Server-Sent Events: an "update" event whenever something came (at most every 100 ms),
  // and a comment every 2 s so that a dead connection is noticed.
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_.fetch_add(1) >= config_.max_streams) {
      streams_.fetch_sub(1);
      res.status = 503;
      res.set_header("Retry-After", "5");
      res.set_content("too many live pages open (web.max_streams)\n", "text/plain");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, seen](std::size_t /*offset*/, httplib::DataSink& sink) {
          if (stopping_) return false;
          const std::uint64_t v = state_.wait_change(*seen, 2000);
          std::string msg;
          if (v != *seen) {
            *seen = v;
            msg = "event: update\ndata: " + std::to_string(v) + "\n\n";
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
          } else {
            msg = ": keep-alive\n\n";
          }
          return sink.write(msg.data(), msg.size());
        },
        [this](bool /*success*/) { streams_.fetch_sub(1); });
  });
  if (!s.set_mount_point("/js", config_.javascript_dir)) {
    spdlog::warn("web.javascript_dir {}: not a directory; the page's charts and map will not load",
                 config_.javascript_dir);
  }
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // the route said why itself
    const char* what = res.status == 404   ? "no such path"
                       : res.status == 400 ? "bad request"
                       : res.status == 413 ? "request too large"
                       : res.status == 414 ? "request URI too long"
                                           : "request refused";
    const nlohmann::json j = {{"error", what}, {"status", res.status}, {"path", req.path}};
    res.set_content(j.dump(), "application/json");
  });
}

void WebService::take_samples() {
  const std::int64_t now = app::wall_clock_ns();
  bias_reader_.take(
      [&](const radreg::BiasEstimate& bias) { state_.put_bias(dds::to_json(bias), now); });
  status_reader_.take(
      [&](const radreg::RegistrarStatus& status) { state_.put_status(dds::to_json(status), now); },
      [&](const radreg::RegistrarStatus& key) { state_.status_gone(key.registrar_id()); });
  sites_reader_.take([&](const radreg::SiteDescriptor& site) {
    state_.put_site(dds::to_json(site));
    // Where its plots are on the map; a descriptor that is not a place is left off it.
    if (std::isfinite(site.lat_deg()) && std::isfinite(site.lon_deg()) &&
        std::abs(site.lat_deg()) <= 90 && std::isfinite(site.height_m())) {
      frames_.insert_or_assign(
          site.site_id(),
          core::SiteFrame(core::Geodetic{site.lat_deg() * M_PI / 180.0,
                                         site.lon_deg() * M_PI / 180.0, site.height_m()}));
    }
  });
  target_reader_.take([&](const radreg::TargetBias& target) {
    state_.put_target_update(now);
    state_.put_target_used(target.target_id(), now);
  });
  plots_reader_.take([&](const radreg::Plot& plot) {
    place(plot.site_id(), plot.target_id(), plot.range_m(), plot.azimuth_rad(),
          plot.elevation_rad(), now);
  });
  batches_reader_.take([&](const radreg::PlotBatch& batch) {
    for (const auto& p : batch.plots())
      place(batch.site_id(), p.target_id(), p.range_m(), p.azimuth_rad(), p.elevation_rad(), now);
  });
}

void WebService::place(const std::string& site, std::uint64_t target, double range_m,
                       double azimuth_rad, double elevation_rad, std::int64_t now) {
  // One position per target and second is all a map shows.
  constexpr std::int64_t kPeriodNs = 1'000'000'000;
  const auto frame = frames_.find(site);
  if (frame == frames_.end() || !std::isfinite(range_m) || !std::isfinite(azimuth_rad) ||
      !std::isfinite(elevation_rad) || range_m <= 0 || !state_.position_due(target, now, kPeriodNs))
    return;
  const core::Geodetic g = core::ecef_to_geodetic(frame->second.enu_to_ecef(
      core::polar_to_enu(Eigen::Vector3d(range_m, azimuth_rad, elevation_rad))));
  state_.put_target_position(target, g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI, site, now);
}

int WebService::run() {
  spdlog::info("radreg-web on domain {}: {}://{}/ (API /api/bias, /api/history, /metrics){}",
               config_.dds.domain, config_.tls ? "https" : "http", config_.listen,
               tokens_ ? ", a token wanted" : "");
  http_thread_ = std::thread([this] {
    if (!server_->listen_after_bind()) {
      if (!stopping_) spdlog::error("the HTTP server on {} stopped", config_.listen);
    }
  });
  std::vector<int> wakes(64);
  while (!stop_requested()) {
    wake_.wait_dequeue_bulk_timed(wakes.begin(), wakes.size(), std::chrono::milliseconds(200));
    while (wake_.try_dequeue_bulk(wakes.begin(), wakes.size()) > 0) {
    }
    take_samples();
  }
  server_->stop();
  if (http_thread_.joinable()) http_thread_.join();
  spdlog::info("radreg-web: stopping");
  return app::kOk;
}

}  // namespace radreg::web
