// The flood measurement of docs/reliability.md ("Capacity"): N fake vehicle
// ids from a plain Cyclone participant beside one real vehicle in real time
// (tests/system/capacity_flood.hpp), printing the real vehicle's longest
// reference gap, guidance_server's RSS and what capacity did. Run by hand:
//   build/tests/bench_capacity_flood --ids 5000 --seconds 30
// [--vendor cyclone|fastdds] [--client cyclone|fastdds] [--max-vehicles 8] [--session-timeout 4]
// [--nav-rate 2] [--nav-seconds 3] [--domain 6] (domains 6 and 7 are its).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "system/capacity_flood.hpp"

int main(int argc, char** argv) {
  using namespace mpcg;
  system_test::FloodSettings s;
  s.domain = 6;
  s.seconds = 30.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--ids") {
      s.ids = std::atoi(value);
    } else if (flag == "--seconds") {
      s.seconds = std::atof(value);
    } else if (flag == "--vendor") {
      s.server_vendor = value;
      s.client_vendor =
          s.server_vendor == "cyclone" ? dds::Vendor::kFastDds : dds::Vendor::kCyclone;
    } else if (flag == "--client") {
      // The real vehicle's vendor (default: the other one than the server's).
      s.client_vendor =
          std::string(value) == "cyclone" ? dds::Vendor::kCyclone : dds::Vendor::kFastDds;
    } else if (flag == "--max-vehicles") {
      s.max_vehicles = static_cast<std::size_t>(std::atol(value));
    } else if (flag == "--session-timeout") {
      s.session_timeout = std::atof(value);
    } else if (flag == "--nav-rate") {
      s.nav_rate = std::atof(value);
    } else if (flag == "--nav-seconds") {
      s.nav_seconds = std::atof(value);
    } else if (flag == "--domain") {
      s.domain = std::atoi(value);
    } else {
      std::fprintf(stderr, "bench_capacity_flood: unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  s.dir = test::scratch("bench-capacity-" + std::to_string(s.ids));
  const system_test::FloodResult r = system_test::run_capacity_flood(s);
  std::printf(
      "server %s, %d fake ids (NavStates at %.1f Hz for %.0f s), %.0f s of flood, "
      "--max-vehicles %zu, --session-timeout %.0f s\n",
      s.server_vendor.c_str(), s.ids, s.nav_rate, s.nav_seconds, s.seconds, s.max_vehicles,
      s.session_timeout);
  std::printf(
      "real vehicle: %llu samples, %llu answered, longest run unanswered %d samples, "
      "longest gap %.3f s, %llu stale-nav references, last line %d, %llu tracking "
      "commands, %llu stalls of its own loop\n",
      static_cast<unsigned long long>(r.real_sent),
      static_cast<unsigned long long>(r.real_references), r.longest_unanswered, r.longest_gap,
      static_cast<unsigned long long>(r.real_stale), r.last_line,
      static_cast<unsigned long long>(r.commands),
      static_cast<unsigned long long>(r.vehicle_stalls));
  std::printf(
      "guidance_server: alive %s, RSS %.1f MB before, %.1f MB max; sessions %ld at the "
      "end, %ld refused, %ld closed for silence\n",
      r.server_alive ? "yes" : "no", r.start_rss_mb, r.max_rss_mb, r.sessions, r.refused,
      r.expired);
  std::printf("logs: %s\n", s.dir.c_str());
  return r.server_alive ? 0 : 1;
}
