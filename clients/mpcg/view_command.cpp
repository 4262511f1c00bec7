// mpcg view: a live web view of the fleet (docs/view.md). A DDS subscriber
// only: its stream readers are best-effort, so however slow the viewer or
// its pages are, no writer of the guidance loop ever waits for it. With
// --replay it serves recorded log.csv files instead, and joins no domain.
#include "view_command.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <thread>

#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"
#include "system_commands.hpp"
#include "view_fleet.hpp"
#include "view_replay.hpp"
#include "view_server.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

constexpr int kViewerNice = 10;

struct ViewOptions {
  process::ProcessOptions process;
  int port = 8080;
  std::string bind = "127.0.0.1";
  std::vector<std::string> replay;
  std::string web = MPCG_VIEW_WEB_DIR;
  double duration = -1.0;  // s; < 0: until SIGINT
};

// Keep-last 16 best effort: a burst survives a busy viewer, and a reliable
// writer never blocks on this reader.
dds::QosProfile watch_qos(dds::MessageType type) {
  dds::QosProfile qos = dds::default_qos(type);
  qos.reliability = dds::Reliability::kBestEffort;
  qos.history_depth = 16;
  qos.deadline = 0.0;
  return qos;
}

void wait_until_stopped(const ViewOptions& o, const std::function<void()>& step) {
  const double start = process::monotonic_seconds();
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    step();
  }
}

void announce(const ViewOptions& o, int port, const char* what) {
  std::printf("mpcg view: %s on http://%s:%d/\n", what, o.bind.c_str(), port);
  std::fflush(stdout);
}

int run_replay(const ViewOptions& o) {
  const std::vector<view::ReplayRun> runs = view::load_replays(o.replay);
  view::ViewServer server(nullptr, &runs, o.web);
  announce(o, server.start(o.bind, o.port), "replaying");
  wait_until_stopped(o, [] { std::this_thread::sleep_for(100ms); });
  return 0;
}

// Nice 10 before any thread starts (Linux threads inherit it): on a host
// shared with the guidance, the viewer's CPU never comes before the loop's.
void yield_to_guidance() {
  if (setpriority(PRIO_PROCESS, 0, kViewerNice) != 0) {
    spdlog::warn("mpcg view: could not lower its priority: {}", std::strerror(errno));
  }
}

int run_live(const ViewOptions& o) {
  yield_to_guidance();
  view::Fleet fleet;
  view::ViewServer server(&fleet, nullptr, o.web);
  const int port = server.start(o.bind, o.port);  // a taken port fails before DDS starts
  auto participant = process::make_participant(o.process, "mpcg-view");
  using dds::MessageType;
  auto navs = participant->create_reader<msg::NavState>(watch_qos(MessageType::kNavState));
  auto refs =
      participant->create_reader<msg::YawRateReference>(watch_qos(MessageType::kYawRateReference));
  auto estimates = process::optional_entity(dds::kTopicCurrentEstimate, [&] {
    return participant->create_reader<msg::CurrentEstimate>(
        watch_qos(MessageType::kCurrentEstimate));
  });
  auto missions = participant->create_reader<msg::Mission>();
  auto configs = participant->create_reader<msg::GuidanceConfig>();
  auto statuses = participant->create_reader<msg::Status>();
  process::Wakeup wakeup;
  navs.set_on_data([&] { wakeup.notify(); });
  refs.set_on_data([&] { wakeup.notify(); });
  announce(o, port, "serving");
  wait_until_stopped(o, [&] {
    wakeup.wait(100ms);
    for (const auto& m : missions.take()) fleet.on_mission(m);
    for (const auto& c : configs.take()) fleet.on_config(c);
    for (const auto& s : statuses.take()) fleet.on_status(s);
    if (estimates) {
      for (const auto& e : estimates.take()) fleet.on_estimate(e);
    }
    // Poses before the references that answer them.
    for (const auto& n : navs.take()) fleet.on_nav(n);
    for (const auto& r : refs.take()) fleet.on_reference(r);
  });
  server.stop();
  return 0;
}

}  // namespace

CommandRunner add_view_command(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("view", "A live web view of the fleet, or of recorded runs (--replay)");
  auto o = std::make_shared<ViewOptions>();
  process::add_process_flags(*command, o->process);
  command->add_option("--port", o->port, "HTTP port (0: any free one, printed)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  command
      ->add_option("--bind", o->bind, "address to serve on (another than loopback only when asked)")
      ->capture_default_str();
  command->add_option("--replay", o->replay, "play these log.csv files instead of DDS");
  command->add_option("--web", o->web, "the page's files")->capture_default_str();
  command->add_option("--duration", o->duration, "exit after this many s (default: never)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    return o->replay.empty() ? run_live(*o) : run_replay(*o);
  };
}

}  // namespace mpcg::cli
