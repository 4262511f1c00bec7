#include "view_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "mpcg/common/input_error.hpp"

namespace mpcg::cli::view {

namespace {

constexpr int kStreamWaitMs = 500;  // a stream's idle keep-alive: how soon a gone client is seen
// At most 20 events a second per client: a fleet's references come one by
// one (800 a second for 100 vehicles at 8 Hz); batching them spares the page
// a JSON parse per reference, and nothing is lost (the cursor keeps the rest).
constexpr auto kEventInterval = std::chrono::milliseconds(50);

void send_json(httplib::Response& res, const nlohmann::json& body) {
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

bool is_ip_address(const std::string& host) {
  in_addr v4{};
  in6_addr v6{};
  return inet_pton(AF_INET, host.c_str(), &v4) == 1 || inet_pton(AF_INET6, host.c_str(), &v6) == 1;
}

// SO_REUSEADDR only: cpp-httplib's default also sets SO_REUSEPORT, with
// which a second viewer would silently share a port that is in use.
void exclusive_port(int sock) {
  int yes = 1;
  setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
}

}  // namespace

ViewServer::ViewServer(const Fleet* fleet, const std::vector<ReplayRun>* runs,
                       const std::filesystem::path& web_dir)
    : fleet_(fleet), runs_(runs), server_(std::make_unique<httplib::Server>()) {
  if (!std::filesystem::is_regular_file(web_dir / "index.html")) {
    throw InputError(
        "--web", "'" + web_dir.string() + "' has no index.html (build the mpcg_view_web target)");
  }
  server_->set_socket_options(exclusive_port);
  server_->set_mount_point("/", web_dir.string());
  add_api_routes();
  if (fleet_ != nullptr) add_event_stream();
}

ViewServer::~ViewServer() {
  stop();
}

void ViewServer::add_api_routes() {
  server_->Get("/api/mode", [this](const httplib::Request&, httplib::Response& res) {
    send_json(res, {{"mode", fleet_ != nullptr ? "live" : "replay"}});
  });
  server_->Get("/api/state", [this](const httplib::Request& req, httplib::Response& res) {
    if (fleet_ != nullptr) return send_json(res, fleet_->state());
    const double t = req.has_param("t") ? std::atof(req.get_param_value("t").c_str()) : 1e300;
    send_json(res, replay_state(*runs_, t));
  });
  if (runs_ == nullptr) return;
  // Built once: the logs do not change while they are served.
  auto body = std::make_shared<std::string>(replay_json(*runs_).dump());
  server_->Get("/api/replay", [body](const httplib::Request&, httplib::Response& res) {
    res.set_content(*body, "application/json");
  });
}

// Server-sent events: an "state" event each time samples came in, with
// only what this client has not had yet (the samples since its last event,
// a vehicle's path once per mission). A client that goes away makes a
// write fail: its stream ends, the viewer goes on.
void ViewServer::add_event_stream() {
  server_->Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    auto cursor = std::make_shared<Cursor>();
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    res.set_chunked_content_provider(
        "text/event-stream", [this, cursor, last](std::size_t, httplib::DataSink& sink) {
          std::this_thread::sleep_until(*last + kEventInterval);
          *last = std::chrono::steady_clock::now();
          if (stopping_) return false;
          const nlohmann::json event = fleet_->next_event(*cursor, kStreamWaitMs);
          const std::string text = event.is_null() ? std::string(": idle\n\n")
                                                   : "event: state\ndata: " + event.dump() + "\n\n";
          return sink.write(text.data(), text.size());
        });
  });
}

int ViewServer::start(const std::string& host, int port) {
  if (!is_ip_address(host)) throw InputError("--bind", "'" + host + "' is not an IP address");
  int bound = port;
  if (port == 0) {
    bound = server_->bind_to_any_port(host);
  } else if (!server_->bind_to_port(host, port)) {
    bound = -1;
  }
  if (bound <= 0) {
    throw InputError("--port", host + ":" + std::to_string(port) +
                                   " cannot be bound (in use?): choose another --port");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  return bound;
}

void ViewServer::stop() {
  stopping_ = true;
  if (fleet_ != nullptr) fleet_->wake_all();
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace mpcg::cli::view
