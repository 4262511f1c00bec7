// The low_level_controller's message handling (LowLevelService) fed a fuzzed
// sequence of NavStates, yaw-rate references and polls, in real time or
// lock-step, for a kinematic or a dynamic vehicle. The handlers must never
// throw, and every command must be finite, within the actuator limits, and
// pass check(ActuatorCommand) and the IDL bounds (what vehicle_sim accepts).
#include <cmath>
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/checks/message_checks.hpp"
#include "mpcg/dds/validate.hpp"
#include "mpcg/low_level/low_level_service.hpp"

namespace {

using namespace mpcg;
using fuzz::expect;

void check_command(const low_level::LowLevelServiceOptions& options,
                   const msg::ActuatorCommand& command) {
  expect(fuzz::accepts("check(ActuatorCommand)", [&] { checks::check(command); }),
         "the service produced a command check(ActuatorCommand) rejects");
  expect(fuzz::accepts("validate_bounds(ActuatorCommand)", [&] { dds::validate_bounds(command); }),
         "the service produced a command the DDS bounds reject");
  if (options.actuation == vehicle::ActuationKind::kForceAndTorque) {
    expect(std::abs(command.yaw_torque) <= options.model.max_yaw_torque,
           "yaw torque beyond the actuator limit: " + std::to_string(command.yaw_torque));
    expect(std::abs(command.surge_force) <= options.model.max_surge_force,
           "surge force beyond the actuator limit: " + std::to_string(command.surge_force));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  low_level::LowLevelServiceOptions options;
  options.actuation = in.ConsumeBool() ? vehicle::ActuationKind::kForceAndTorque
                                       : vehicle::ActuationKind::kSpeedAndYawRate;
  options.lockstep = in.ConsumeBool();
  options.r_max = in.ConsumeBool() ? 0.0 : 0.3490658503988659;
  low_level::LowLevelService service(options);
  double now = 0.0;
  for (int op = 0; op < 32 && in.remaining_bytes() > 0; ++op) {
    std::optional<msg::ActuatorCommand> command;
    std::vector<msg::ActuatorCommand> polled;
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
      case 0: {
        const msg::NavState nav = fuzz::nav_state(in);
        if (!fuzz::delivered(nav, [](const auto& x) { dds::validate_bounds(x); })) break;
        fuzz::no_throw("on_nav_state", [&] { command = service.on_nav_state(nav, now); });
        break;
      }
      case 1: {
        const msg::YawRateReference ref = fuzz::yaw_rate_reference(in);
        if (!fuzz::delivered(ref, [](const auto& x) { dds::validate_bounds(x); })) break;
        fuzz::no_throw("on_reference", [&] { command = service.on_reference(ref, now); });
        if (command) {
          expect(command->seq == ref.seq && command->vehicle_id == ref.vehicle_id,
                 "the command does not answer its reference");
        }
        break;
      }
      default:
        now += in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
        fuzz::no_throw("poll", [&] { polled = service.poll(now); });
    }
    if (command) check_command(options, *command);
    for (const msg::ActuatorCommand& c : polled) check_command(options, c);
  }
  return 0;
}
