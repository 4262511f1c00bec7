// Shared pieces of the libFuzzer targets: the invariant checks (abort with a
// message, so libFuzzer records the input as a crash) and the decoding of
// fuzz bytes into numbers, strings and the DDS message structs.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/messages.hpp"

namespace mpcg::fuzz {

/// An invariant broke: report it and abort (libFuzzer saves the input).
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void expect(bool condition, const std::string& what) {
  if (!condition) fail(what);
}

/// Runs `step`; true if it returned, false if it rejected the input with an
/// mpcg::InputError naming a field. Any other exception breaks the contract
/// "bad input -> InputError naming the field" and aborts.
template <class Step>
bool accepts(const char* what, Step&& step) {
  try {
    step();
    return true;
  } catch (const InputError& error) {
    if (error.field().empty())
      fail(std::string(what) + ": InputError without a field: " + error.what());
    return false;
  } catch (const std::exception& error) {
    fail(std::string(what) + ": threw a non-InputError exception: " + error.what());
  } catch (...) {
    fail(std::string(what) + ": threw a non-std exception");
  }
}

/// What a DDS reader hands the process: samples outside the IDL's bounds
/// (long or NUL-carrying ids, nanosec >= 1e9, enums out of range) are dropped
/// by the reader (dds::validate_bounds), so a service never sees them.
template <class Message, class Validate>
bool delivered(const Message& message, Validate&& validate_bounds) {
  return accepts("validate_bounds", [&] { validate_bounds(message); });
}

/// Runs `step`, which must not throw at all (a service's message handler:
/// an exception there would end the process).
template <class Step>
void no_throw(const char* what, Step&& step) {
  try {
    step();
  } catch (const std::exception& error) {
    fail(std::string(what) + " threw: " + error.what());
  } catch (...) {
    fail(std::string(what) + " threw a non-std exception");
  }
}

/// Writes `text` to this process's scratch file (for parsers that take a
/// path) and returns the path. One file per process: libFuzzer's -jobs and
/// -fork workers are separate processes.
inline std::string scratch_file(const std::string& text, const char* suffix) {
  const char* dir = std::getenv("TMPDIR");
  const std::string path =
      std::string(dir && *dir ? dir : "/tmp") + "/mpcg-fuzz-" + std::to_string(::getpid()) + suffix;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) fail("cannot write the scratch file " + path);
  return path;
}

/// A double: mostly plausible magnitudes (so consumers get past the checks),
/// sometimes the values that break arithmetic (NaN, infinities, extremes).
inline double number(FuzzedDataProvider& in, double typical = 100.0) {
  constexpr double kSpecial[] = {0.0,
                                 -0.0,
                                 1.0,
                                 -1.0,
                                 std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::max(),
                                 -std::numeric_limits<double>::max(),
                                 std::numeric_limits<double>::min(),
                                 std::numeric_limits<double>::denorm_min(),
                                 1e-300,
                                 1e6,
                                 1e300,
                                 3.141592653589793,
                                 0.3490658503988659};
  const auto mode = in.ConsumeIntegralInRange<int>(0, 7);
  if (mode == 0) return in.PickValueInArray(kSpecial);
  if (mode == 1) return in.ConsumeFloatingPoint<double>();
  const double scale = mode == 2 ? typical * 1e4 : typical;
  return in.ConsumeFloatingPointInRange<double>(-scale, scale);
}

/// A non-negative plausible double (speeds, times), with the same extremes.
inline double positive_number(FuzzedDataProvider& in, double typical) {
  const double value = number(in, typical);
  return std::isnan(value) ? value : std::abs(value);
}

/// Mostly small integers (grid sizes, degrees), sometimes any 32-bit value.
inline std::int32_t integer(FuzzedDataProvider& in, std::int32_t small_max) {
  if (in.ConsumeBool()) return in.ConsumeIntegral<std::int32_t>();
  return in.ConsumeIntegralInRange<std::int32_t>(-1, small_max);
}

/// A vehicle id: usually one of two fleet names, sometimes anything
/// (empty, too long, with a NUL).
inline std::string vehicle_id(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
    case 1:
      return "asv-1";
    case 2:
      return "asv-2";
    default:
      return in.ConsumeRandomLengthString(40);
  }
}

/// An enum from its raw 32-bit value: usually in range, sometimes not.
template <class Enum>
Enum enum_value(FuzzedDataProvider& in, Enum last) {
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
    return static_cast<Enum>(in.ConsumeIntegral<std::uint32_t>());
  return static_cast<Enum>(
      in.ConsumeIntegralInRange<std::uint32_t>(0, static_cast<std::uint32_t>(last)));
}

inline msg::Time time_stamp(FuzzedDataProvider& in) {
  msg::Time t;
  t.sec = in.ConsumeBool() ? in.ConsumeIntegral<std::int64_t>()
                           : in.ConsumeIntegralInRange<std::int64_t>(0, 1000);
  t.nanosec = in.ConsumeIntegralInRange<int>(0, 15) == 0
                  ? in.ConsumeIntegral<std::uint32_t>()
                  : in.ConsumeIntegralInRange<std::uint32_t>(0, 999999999u);
  return t;
}

inline msg::NavState nav_state(FuzzedDataProvider& in) {
  msg::NavState nav;
  if (in.ConsumeIntegralInRange<int>(0, 3) != 0) {
    // A plausible sample of asv-1 near the missions' start, so that most
    // samples reach guidance; the rest exercise the checks.
    nav.vehicle_id = "asv-1";
    nav.stamp = time_stamp(in);
    nav.seq = in.ConsumeIntegralInRange<std::uint64_t>(0, 64);
    nav.x = in.ConsumeFloatingPointInRange<double>(-50.0, 50.0);
    nav.y = in.ConsumeFloatingPointInRange<double>(-50.0, 50.0);
    nav.psi = in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
    nav.u = in.ConsumeFloatingPointInRange<double>(0.0, 2.0);
    nav.r = in.ConsumeFloatingPointInRange<double>(-0.5, 0.5);
    return nav;
  }
  nav.vehicle_id = vehicle_id(in);
  nav.stamp = time_stamp(in);
  nav.seq = in.ConsumeIntegralInRange<std::uint64_t>(0, 64);
  nav.x = number(in);
  nav.y = number(in);
  nav.psi = number(in, 10.0);
  nav.u = positive_number(in, 2.0);
  nav.r = number(in, 0.5);
  nav.depth = positive_number(in, 10.0);
  nav.source = enum_value(in, msg::NavSource::kFilter);
  nav.quality = in.ConsumeBool() ? 1.0 : number(in, 1.0);
  return nav;
}

inline msg::Mission mission(FuzzedDataProvider& in) {
  msg::Mission m;
  m.vehicle_id = vehicle_id(in);
  m.mission_id = in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
  m.kind = enum_value(in, msg::MissionKind::kLawnmower);
  const auto count = in.ConsumeIntegralInRange<std::size_t>(0, in.ConsumeBool() ? 8 : 300);
  for (std::size_t i = 0; i < count && in.remaining_bytes() > 0; ++i)
    m.waypoints.push_back({number(in), number(in)});
  m.lawnmower.origin = {number(in), number(in)};
  m.lawnmower.heading = number(in, 10.0);
  m.lawnmower.leg_length = positive_number(in, 50.0);
  m.lawnmower.spacing = number(in, 10.0);
  m.lawnmower.legs = integer(in, 8);
  m.surge_speed = positive_number(in, 2.0);
  m.guidance_law = enum_value(in, msg::GuidanceLaw::kLos);
  m.switch_distance = positive_number(in, 5.0);
  return m;
}

inline msg::GuidanceConfig guidance_config(FuzzedDataProvider& in) {
  msg::GuidanceConfig c;  // the defaults, then each field possibly replaced
  c.vehicle_id = vehicle_id(in);
  c.config_id = in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
  if (in.ConsumeBool()) c.Tp = positive_number(in, 60.0);
  if (in.ConsumeBool()) c.Nsteps = integer(in, 30);
  if (in.ConsumeBool()) c.horizon_mode = enum_value(in, msg::HorizonMode::kControlHorizon);
  if (in.ConsumeBool()) c.Ts = positive_number(in, 1.0);
  if (in.ConsumeBool()) c.model = enum_value(in, msg::PredictionModel::kSin);
  if (in.ConsumeBool()) c.use_dint = in.ConsumeBool();
  if (in.ConsumeBool()) c.Kd = number(in, 10.0);
  if (in.ConsumeBool()) c.Kbeta = number(in, 10.0);
  if (in.ConsumeBool()) c.Kdint = number(in, 1.0);
  if (in.ConsumeBool()) c.r_max = positive_number(in, 1.0);
  if (in.ConsumeBool()) c.beta_bound = positive_number(in, 4.0);
  if (in.ConsumeBool()) c.nu_hat = number(in, 1.0);
  if (in.ConsumeBool()) c.collocation_degree = integer(in, 6);
  if (in.ConsumeBool()) c.elements_per_interval = integer(in, 4);
  if (in.ConsumeBool()) c.max_solve_time = positive_number(in, 0.2);
  return c;
}

inline msg::YawRateReference yaw_rate_reference(FuzzedDataProvider& in) {
  msg::YawRateReference r;
  r.vehicle_id = vehicle_id(in);
  r.stamp = time_stamp(in);
  r.seq = in.ConsumeIntegralInRange<std::uint64_t>(0, 64);
  r.mission_id = in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
  r.guidance_law = enum_value(in, msg::GuidanceLaw::kLos);
  r.r_ref = number(in, 0.5);
  r.u_ref = positive_number(in, 2.0);
  r.psi_ref = number(in, 10.0);
  r.active_line = integer(in, 10);
  r.mission_complete = in.ConsumeBool();
  r.d = number(in);
  r.beta = number(in, 4.0);
  r.d_int = number(in);
  r.solver_status = enum_value(in, msg::SolverStatus::kFailed);
  r.iterations = integer(in, 100);
  r.solve_time = positive_number(in, 0.1);
  const auto count = in.ConsumeIntegralInRange<std::size_t>(0, in.ConsumeBool() ? 4 : 300);
  for (std::size_t i = 0; i < count && in.remaining_bytes() > 0; ++i)
    r.horizon.push_back({number(in, 30.0), number(in), number(in, 4.0), number(in, 0.5)});
  return r;
}

inline msg::ActuatorCommand actuator_command(FuzzedDataProvider& in) {
  msg::ActuatorCommand c;
  c.vehicle_id = vehicle_id(in);
  c.stamp = time_stamp(in);
  c.seq = in.ConsumeIntegralInRange<std::uint64_t>(0, 64);
  c.surge_speed = number(in, 2.0);
  c.yaw_rate = number(in, 0.5);
  c.surge_force = number(in, 100.0);
  c.yaw_torque = number(in, 10.0);
  c.mode = enum_value(in, msg::ActuatorMode::kSafeHold);
  return c;
}

inline msg::Status status(FuzzedDataProvider& in) {
  msg::Status s;
  s.vehicle_id = vehicle_id(in);
  s.process = in.ConsumeRandomLengthString(40);
  s.stamp = time_stamp(in);
  s.state = enum_value(in, msg::ProcessState::kFailed);
  s.rejected_messages = in.ConsumeIntegral<std::uint64_t>();
  s.text = in.ConsumeRandomLengthString(300);
  return s;
}

}  // namespace mpcg::fuzz
