// A reference writer in a process of its own, for the ownership tests
// (test_dds_ownership.cpp): `ownership_peer VENDOR DOMAIN STRENGTH` writes
// one YawRateReference for "asv-1" every Ts = 0.125 s with the default
// (exclusive) QoS and the given strength, seq = the wall clock in periods
// (so that two peers write the same seq in the same period) and r_ref =
// the strength, until killed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "mpcg/dds/participant.hpp"

int main(int argc, char** argv) {
  using namespace mpcg;
  if (argc != 4) {
    std::fprintf(stderr, "usage: ownership_peer cyclone|fastdds DOMAIN STRENGTH\n");
    return 2;
  }
  const dds::Vendor vendor = dds::parse_vendor(argv[1]);
  const int domain = dds::parse_domain(argv[2]);
  const long strength = std::stol(argv[3]);
  auto participant = dds::make_participant(vendor, domain);
  dds::QosProfile qos = participant->default_qos(dds::MessageType::kYawRateReference);
  qos.ownership_strength = strength;
  auto writer = participant->create_writer<msg::YawRateReference>(qos);
  constexpr double kTs = 0.125;
  auto period_now = [&] {
    const double wall =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    return static_cast<std::uint64_t>(std::floor(wall / kTs));
  };
  std::uint64_t last = 0;
  for (;;) {
    const std::uint64_t period = period_now();
    if (period != last) {
      msg::YawRateReference ref;
      ref.vehicle_id = "asv-1";
      ref.seq = period;
      ref.r_ref = static_cast<double>(strength) * 1e-3;
      writer.write(ref);
      last = period;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
