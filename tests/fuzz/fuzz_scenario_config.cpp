// A YAML scenario file as `mpcg simulate/compare/mission --config`,
// vehicle_sim and low_level_controller read it (scenarios::apply_yaml_file), then
// validated, then turned into what `mpcg mission` publishes. A bad file must
// be an InputError naming the key; an accepted scenario must give a
// GuidanceConfig the guidance_server accepts, and a guidance law that builds.
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/checks/message_checks.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/closed_loop.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mpcg;
  using fuzz::accepts;
  using fuzz::expect;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = fuzz::scratch_file(text, ".yaml");
  scenarios::Scenario scenario;
  if (!accepts("scenarios::apply_yaml_file", [&] { scenarios::apply_yaml_file(scenario, file); }))
    return 0;
  if (!accepts("scenarios::validate", [&] { scenarios::validate(scenario); })) return 0;

  // `mpcg mission --config`: the mission and the configuration it publishes.
  msg::Mission mission;
  mission.vehicle_id = "asv-1";
  mission.kind = msg::MissionKind::kWaypoints;
  for (const path::Point& p : scenario.waypoints) mission.waypoints.push_back({p.x, p.y});
  mission.surge_speed = scenario.U;
  mission.switch_distance = scenario.switch_distance;
  accepts("check(Mission)", [&] { checks::check(mission); });  // > 256 waypoints: rejected
  msg::GuidanceConfig config = checks::to_guidance_config(scenarios::effective_mpc(scenario));
  config.vehicle_id = "asv-1";
  expect(
      accepts("to_mpc_settings",
              [&] { checks::to_mpc_settings(config, mpc::simulated_time_settings(), scenario.U); }),
      "a valid scenario's GuidanceConfig is rejected by the guidance_server");

  // What `mpcg simulate` builds first: the guidance law (the MPC's NLP).
  accepts("make_guidance", [&] { simulation::make_guidance(scenario); });
  return 0;
}
