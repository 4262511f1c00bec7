// Helpers shared by the DDS tests: sample messages with every field set, and
// bounded waits. Every test uses its own DDS domain id (see the ranges in
// docs/dds.md), so parallel tests never meet.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/dds/participant.hpp"

namespace mpcg::dds {

/// For readable test names in gtest and ctest output.
inline void PrintTo(Vendor vendor, std::ostream* out) {
  *out << to_string(vendor);
}

}  // namespace mpcg::dds

namespace mpcg::dds::test {

using namespace std::chrono_literals;

inline constexpr auto kMatchTimeout = 5s;
inline constexpr auto kDataTimeout = 5s;

inline const char* vendor_label(Vendor vendor) {
  return vendor == Vendor::kCyclone ? "Cyclone" : "FastDds";
}

/// Runs `f`, expects an InputError naming `field`.
template <class F>
void expect_input_error(const std::string& field, F f) {
  try {
    f();
    ADD_FAILURE() << "expected InputError for " << field;
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

/// The vendor of the writing and of the reading side, and the pair's index
/// within its suite (part of the domain id).
struct VendorPair {
  Vendor writer;
  Vendor reader;
  int index;
};

/// The four pairs (two round trips, two across vendors), in index order,
/// and their test names ("CycloneToFastDds"), for INSTANTIATE_TEST_SUITE_P.
inline auto all_vendor_pairs() {
  return ::testing::Values(VendorPair{Vendor::kCyclone, Vendor::kCyclone, 0},
                           VendorPair{Vendor::kFastDds, Vendor::kFastDds, 1},
                           VendorPair{Vendor::kCyclone, Vendor::kFastDds, 2},
                           VendorPair{Vendor::kFastDds, Vendor::kCyclone, 3});
}
inline std::string vendor_pair_name(const ::testing::TestParamInfo<VendorPair>& p) {
  return std::string(vendor_label(p.param.writer)) + "To" + vendor_label(p.param.reader);
}

inline void PrintTo(const VendorPair& value, std::ostream* out) {
  *out << to_string(value.writer) << " -> " << to_string(value.reader);
}

/// A subscribing and a publishing participant on one domain with a reader
/// and a writer of T; the test waits for them to match.
template <class T>
struct Link {
  std::shared_ptr<Participant> subscriber;
  std::shared_ptr<Participant> publisher;
  Reader<T> reader;
  Writer<T> writer;
};

/// The subscriber (and its reader) is made first, as the tests always did.
template <class T>
Link<T> make_link(Vendor writer_vendor, Vendor reader_vendor, int domain,
                  const ParticipantOptions& options = {}) {
  auto subscriber = make_participant(reader_vendor, domain, options);
  auto publisher = make_participant(writer_vendor, domain, options);
  Reader<T> reader = subscriber->create_reader<T>();
  Writer<T> writer = publisher->create_writer<T>();
  return {std::move(subscriber), std::move(publisher), std::move(reader), std::move(writer)};
}

// Samples with every field away from its default, doubles not exactly
// representable in decimal, and strings and sequences of odd lengths.
inline msg::NavState sample_nav_state(const std::string& vehicle = "auv-1") {
  msg::NavState s;
  s.vehicle_id = vehicle;
  s.stamp = msg::Time{1700000000, 125000001};
  s.seq = 0x1234567890ull;
  s.x = 12.345678901234;
  s.y = -98.7654321;
  s.psi = 3.141592653589793;
  s.u = 0.5000001;
  s.r = -0.2094395102393195;
  s.depth = 1.4;
  s.source = msg::NavSource::kUsbl;
  s.quality = 0.73;
  return s;
}

inline msg::Mission sample_mission(const std::string& vehicle = "auv-1", std::uint32_t id = 7,
                                   std::size_t waypoints = 5) {
  msg::Mission s;
  s.vehicle_id = vehicle;
  s.mission_id = id;
  s.kind = msg::MissionKind::kLawnmower;
  for (std::size_t i = 0; i < waypoints; ++i) {
    s.waypoints.push_back(msg::Point2{0.1 * static_cast<double>(i) + 1e-7,
                                      -20.0 * static_cast<double>(i % 2) + 1.0 / 3.0});
  }
  s.lawnmower.origin = msg::Point2{-3.25, 4.5};
  s.lawnmower.heading = 1.5707963267948966;
  s.lawnmower.leg_length = 20.0;
  s.lawnmower.spacing = -5.0;
  s.lawnmower.legs = 4;
  s.surge_speed = 0.2;
  s.guidance_law = msg::GuidanceLaw::kIlos;
  s.switch_distance = 1.75;
  s.turn_radius = 2.5;
  return s;
}

inline msg::GuidanceConfig sample_guidance_config(const std::string& vehicle = "auv-1") {
  msg::GuidanceConfig s;
  s.vehicle_id = vehicle;
  s.config_id = 42;
  s.Tp = 29.5;
  s.Nsteps = 15;
  s.horizon_mode = msg::HorizonMode::kControlHorizon;
  s.Ts = 0.1;
  s.model = msg::PredictionModel::kSin;
  s.use_dint = false;
  s.Kd = 2.0;
  s.Kbeta = 5.0;
  s.Kdint = 0.001;
  s.r_max = 0.20943951023931953;
  s.beta_bound = 3.0;
  s.nu_hat = -0.2;
  s.collocation_degree = 4;
  s.elements_per_interval = 2;
  s.max_solve_time = 0.05;
  s.tol = 1e-7;
  s.acceptable_tol = 3e-5;
  s.max_iter = 37;
  s.d_int_zone = 1.5;
  s.path_model = true;
  s.current_estimation = true;
  s.current_estimator.gate = 9.21;
  s.current_estimator.max_consecutive_rejections = 7;
  s.current_estimator.min_samples = 12;
  s.current_estimator.valid_sigma = 0.025;
  return s;
}

inline msg::YawRateReference sample_reference(const std::string& vehicle = "auv-1",
                                              std::size_t horizon = 11) {
  msg::YawRateReference s;
  s.vehicle_id = vehicle;
  s.stamp = msg::Time{-5, 999999999};
  s.seq = 99;
  s.mission_id = 3;
  s.guidance_law = msg::GuidanceLaw::kLcf;
  s.r_ref = -0.1234;
  s.u_ref = 0.5;
  s.psi_ref = -2.5;
  s.active_line = 2;
  s.mission_complete = true;
  s.d = -0.75;
  s.beta = 0.33;
  s.d_int = 12.5;
  s.solver_status = msg::SolverStatus::kFallbackShifted;
  s.iterations = 17;
  s.solve_time = 0.0042;
  for (std::size_t i = 0; i < horizon; ++i) {
    const double k = static_cast<double>(i);
    s.horizon.push_back(msg::HorizonPoint{3.0 * k, 0.1 * k - 1.0, -0.01 * k, 0.2 - 0.03 * k});
  }
  return s;
}

inline msg::ActuatorCommand sample_command(const std::string& vehicle = "auv-1") {
  msg::ActuatorCommand s;
  s.vehicle_id = vehicle;
  s.stamp = msg::Time{12, 500000000};
  s.seq = 100;
  s.surge_speed = 0.2;
  s.yaw_rate = -0.05;
  s.surge_force = 12.5;
  s.yaw_torque = -3.25;
  s.mode = msg::ActuatorMode::kSafeHold;
  return s;
}

inline msg::Status sample_status(const std::string& vehicle = "auv-1",
                                 const std::string& process = "guidance_server") {
  msg::Status s;
  s.vehicle_id = vehicle;
  s.process = process;
  s.stamp = msg::Time{1700000001, 1};
  s.state = msg::ProcessState::kDegraded;
  s.rejected_messages = 3;
  s.deadline_misses = 4;
  s.solver_failures = 5;
  s.published = 6000000000ull;
  s.received = 7;
  s.text = "NavState stale for 0.5 s; holding a safe reference";
  s.incompatible_qos = 8;
  s.incompatible_qos_last = "mpcg/nav_state reliability";
  s.liveliness_lost = 9;
  s.dds_recoveries = 2;
  return s;
}

inline msg::CurrentEstimate sample_current_estimate(const std::string& vehicle = "auv-1") {
  msg::CurrentEstimate s;
  s.vehicle_id = vehicle;
  s.stamp = msg::Time{1700000002, 125000000};
  s.seq = 4242;
  s.mission_id = 8;
  s.nu_x = 0.1414;
  s.nu_y = -0.0707;
  s.sigma_x = 0.012;
  s.sigma_y = 0.015;
  s.cov_xy = -1.5e-5;
  s.valid = true;
  s.samples = 333;
  return s;
}

/// Reads (without taking) until `done(samples)` holds or the timeout passes;
/// returns the last samples read.
template <class T, class Done>
std::vector<T> read_until(Reader<T>& reader, Done done,
                          std::chrono::nanoseconds timeout = kDataTimeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<T> samples = reader.read();
  while (!done(samples) && std::chrono::steady_clock::now() < deadline) {
    reader.wait_for_data(20ms);
    samples = reader.read();
  }
  return samples;
}

template <class T>
const T* find_vehicle(const std::vector<T>& samples, const std::string& vehicle) {
  for (const auto& s : samples) {
    if (s.vehicle_id == vehicle) return &s;
  }
  return nullptr;
}

}  // namespace mpcg::dds::test
