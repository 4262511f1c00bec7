// The options of `mpcg record`, shared by its native recorder
// (record_command.cpp) and its ROS 2 one (ros2_record.cpp).
#pragma once

#include <string>

#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"

namespace mpcg::cli {

struct RecordOptions {
  process::ProcessOptions process;
  std::string vehicle = "asv-1";
  std::string config;
  std::string preset;  // overrides the config's; "" keeps it (default mission)
  std::string out = "runs/record";
  double duration = 120.0;  // s of the run's own time
  bool until_complete = false;
  bool plot = false;                    // --plot: the run's figures beside its log
  double timeout = 900.0;               // s of wall time, whatever happens
  std::string ros2_namespace = "asv1";  // --ros2: the vehicle's namespace and id
  std::string frame_id = ros2::kDefaultMapFrame;
};

/// `mpcg record --ros2`: the same log.csv and summary.json from the ROS 2
/// profile's topics (ros2_record.cpp). Its exit status.
int run_ros2_record(const RecordOptions& options);

}  // namespace mpcg::cli
