// The sub-commands that talk to the DDS system (docs/integration.md):
// mission, record, monitor, launch. Kept apart from commands.hpp so the
// in-process commands (and their tests) do not link the middleware.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::cli {

CommandRunner add_mission_command(CLI::App& app);
CommandRunner add_record_command(CLI::App& app);
CommandRunner add_monitor_command(CLI::App& app);
CommandRunner add_launch_command(CLI::App& app);

/// What `mpcg launch` starts its mission client with, checked as that
/// client checks it before publishing (InputError naming the field), so a
/// bad config is refused before any process starts.
void check_launch_mission(const std::string& config, const std::string& preset,
                          const std::string& vehicle, bool ros2);

/// The default mission (docs/scenarios.md): a lawnmower of 4 legs of
/// 20 m, 5 m apart, from the origin along +x, at the scenario's U, turning
/// on semicircles (default_lawnmower_turn_radius) from one leg to the next.
msg::Mission default_lawnmower_mission(const std::string& vehicle_id, double surge_speed);

/// m, half the default lawnmower's spacing.
double default_lawnmower_turn_radius();

/// The scenario `mpcg launch` runs by default: `mpcg simulate`'s defaults
/// with the default lawnmower's waypoints and a duration long enough to
/// finish it.
scenarios::Scenario default_lawnmower_scenario();

}  // namespace mpcg::cli
