# The simulated vehicle behind vehicle_sim: scenario model and state, one Ts
# per step, and (for --ros2, whose cmd_vel is a reference) the in-process
# low-level controller. No middleware.
add_library(mpcg_vehicle_service src/vehicle_simulator.cpp src/cmd_vel_tracker.cpp)
target_include_directories(mpcg_vehicle_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_vehicle_service PUBLIC mpcg_scenario mpcg_checks mpcg_messages
                                                  mpcg_control
                                           PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_vehicle_service)
