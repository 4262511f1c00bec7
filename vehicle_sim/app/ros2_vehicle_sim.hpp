// vehicle_sim --ros2: the simulated vehicle in the ROS 2 profile
// (docs/ros2.md). Publishes nav_msgs/Odometry on rt/NS/odom and takes
// geometry_msgs/Twist on rt/NS/cmd_vel, a surge and yaw-rate reference that
// the in-process low-level controller (CmdVelTracker) turns into the
// actuator command, as low_level_controller does natively.
#pragma once

#include "mpcg/scenario/scenario.hpp"
#include "sim_options.hpp"

namespace mpcg::vehicle_app {

/// Runs the vehicle until the scenario's duration or a stop signal; 0, or
/// 1 when its peers never came. Throws InputError for bad options.
int run_ros2_vehicle_sim(const SimOptions& options, const scenarios::Scenario& scenario);

}  // namespace mpcg::vehicle_app
