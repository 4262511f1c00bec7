// Helpers of the system tests: those of every test that runs the built
// executables (support/processes.hpp), and a guidance_server with a Fast DDS
// client facing it.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mpcg/dds/participant.hpp"
#include "mpcg/process/child_process.hpp"
#include "support/missions.hpp"
#include "support/processes.hpp"

namespace mpcg::system_test {

namespace fs = std::filesystem;

using test::bin;
using test::file_text;
using test::line_mission;
using test::number;
using test::read_json;
using test::read_log;
using test::Row;
using test::run;
using test::scratch;
using test::write_file;

inline std::vector<std::string> with_dds(std::vector<std::string> argv, int domain) {
  argv.insert(argv.end(), {"--dds", "cyclone", "--domain", std::to_string(domain)});
  return argv;
}

/// A guidance_server (Cyclone) on `domain`, logging to dir/guidance.log, and
/// a Fast DDS participant facing it across vendors with the writers a test
/// feeds it through and the readers it is judged by.
struct GuidanceServerClient {
  GuidanceServerClient(int domain, const fs::path& dir)
      : server("guidance", with_dds({bin("guidance_server")}, domain),
               (dir / "guidance.log").string()),
        participant(dds::make_participant(dds::Vendor::kFastDds, domain)),
        missions(participant->create_writer<msg::Mission>()),
        configs(participant->create_writer<msg::GuidanceConfig>()),
        navs(participant->create_writer<msg::NavState>()),
        refs(participant->create_reader<msg::YawRateReference>()),
        statuses(participant->create_reader<msg::Status>()) {}

  process::ChildProcess server;
  std::shared_ptr<dds::Participant> participant;
  dds::Writer<msg::Mission> missions;
  dds::Writer<msg::GuidanceConfig> configs;
  dds::Writer<msg::NavState> navs;
  dds::Reader<msg::YawRateReference> refs;
  dds::Reader<msg::Status> statuses;
};

/// The yaw-rate bound of the scenarios here (the default 20 deg/s).
constexpr double kRmax = 20.0 * 3.14159265358979323846 / 180.0;

}  // namespace mpcg::system_test
