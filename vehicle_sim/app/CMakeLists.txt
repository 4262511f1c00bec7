# The vehicle_sim process: VehicleSimulator behind DDS.
add_executable(vehicle_sim main.cpp)
target_link_libraries(vehicle_sim PRIVATE mpcg_vehicle_service mpcg_process spdlog::spdlog)
mpcg_set_warnings(vehicle_sim)
