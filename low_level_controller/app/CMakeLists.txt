# The low_level_controller process: LowLevelService behind DDS, on the
# native topics or in the ROS 2 profile.
add_executable(low_level_controller main.cpp ros2_controller.cpp)
target_link_libraries(low_level_controller PRIVATE mpcg_low_level_service mpcg_scenario mpcg_process
                                                   mpcg_ros2 spdlog::spdlog)
mpcg_set_warnings(low_level_controller)
