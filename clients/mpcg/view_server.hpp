// mpcg view's HTTP side (cpp-httplib): the page's static files, GET
// /api/state, and the server-sent-event stream GET /api/events; in replay
// mode GET /api/replay instead of the stream (docs/view.md).
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "view_fleet.hpp"
#include "view_replay.hpp"

namespace httplib {
class Server;
}

namespace mpcg::cli::view {

class ViewServer {
 public:
  /// Live: `fleet` is read, never written. Replay: `runs`, and no fleet.
  ViewServer(const Fleet* fleet, const std::vector<ReplayRun>* runs,
             const std::filesystem::path& web_dir);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// Binds host:port (0: any free port) and serves from a thread of its
  /// own; returns the port. Throws InputError("--port") when the port is
  /// taken, InputError("--bind") for an address it cannot bind.
  int start(const std::string& host, int port);
  void stop();

 private:
  void add_api_routes();
  void add_event_stream();

  const Fleet* fleet_;
  const std::vector<ReplayRun>* runs_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
};

}  // namespace mpcg::cli::view
