# The simulated vehicle behind vehicle_sim: scenario model and state, one Ts
# per step. No middleware.
add_library(mpcg_vehicle_service src/vehicle_simulator.cpp)
target_include_directories(mpcg_vehicle_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_vehicle_service PUBLIC mpcg_scenario mpcg_checks mpcg_messages
                                           PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_vehicle_service)
