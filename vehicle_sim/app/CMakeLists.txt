# The vehicle_sim process: VehicleSimulator behind DDS (native, or --ros2).
add_executable(vehicle_sim main.cpp ros2_vehicle_sim.cpp)
target_link_libraries(vehicle_sim PRIVATE mpcg_vehicle_service mpcg_process mpcg_ros2
                                          spdlog::spdlog)
mpcg_set_warnings(vehicle_sim)
