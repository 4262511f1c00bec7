# The guidance_server process: GuidanceService behind DDS, on the native
# topics or in the ROS 2 profile.
add_executable(guidance_server main.cpp server_options.cpp native_server.cpp ros2_server.cpp)
target_link_libraries(guidance_server PRIVATE mpcg_guidance_service mpcg_scenario mpcg_process
                                              mpcg_ros2 spdlog::spdlog)
mpcg_set_warnings(guidance_server)
