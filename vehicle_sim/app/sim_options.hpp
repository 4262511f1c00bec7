// vehicle_sim's options, shared by its native and its ROS 2 adapter.
#pragma once

#include <string>

#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"

namespace mpcg::vehicle_app {

struct SimOptions {
  process::ProcessOptions process;
  std::string vehicle = "asv-1";
  unsigned wait_readers = 2;  // guidance_server and low_level_controller (--ros2: 1)
  double republish_ms = 5.0;
  double start_timeout = 30.0;
  double command_timeout = 1.0;  // real time; lock-step: kLockstepCommandTimeout
  std::string state_file;
  std::string ros2_namespace = "asv1";  // --ros2: the vehicle id
  std::string frame_id = ros2::kDefaultMapFrame;
};

}  // namespace mpcg::vehicle_app
