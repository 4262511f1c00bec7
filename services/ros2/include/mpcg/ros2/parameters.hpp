// ROS 2 parameters files (`--params-file`, the format `ros2 run ... --ros-args
// --params-file` reads) as scenario settings:
//
//   /**:
//     ros__parameters:
//       U: 0.5
//       turn_radius: 2.5
//   /asv1/guidance_server:
//     ros__parameters:
//       Tp: 15.0
//
// The keys are the scenario table's (scenario_config.hpp; '_' for '-').
#pragma once

#include <filesystem>
#include <string>

#include "mpcg/scenario/scenario.hpp"

namespace mpcg::ros2 {

/// Applies the blocks of `file` that name `node` to `scenario`, in the order
/// "/**", "node" (or "/node"), "/ns/node" for a non-empty `ns` (so the most
/// specific wins). Throws InputError naming the key for a bad or unknown
/// setting (as a --config file does), the file and block for a block without
/// ros__parameters, and "params-file" for a file that cannot be read or is
/// not a mapping.
void apply_parameters_file(scenarios::Scenario& scenario, const std::filesystem::path& file,
                           const std::string& node, const std::string& ns = "");

}  // namespace mpcg::ros2
