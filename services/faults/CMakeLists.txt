# Fault injection (issue 7): the fault-injecting channel (mpcg_faults, no
# middleware), the in-process real-time loop with the channel before the
# guidance (mpcg_fault_loop), and the fault_proxy process that puts the
# channel between two DDS domains.
add_library(mpcg_faults src/fault_channel.cpp)
target_include_directories(mpcg_faults PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_faults PUBLIC mpcg_messages mpcg_navigation mpcg_common)
mpcg_set_warnings(mpcg_faults)

add_library(mpcg_fault_loop src/fault_loop.cpp)
target_include_directories(mpcg_fault_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_fault_loop PUBLIC mpcg_faults mpcg_simulation mpcg_checks
                                      PRIVATE mpcg_guidance_service mpcg_low_level_service
                                              mpcg_vehicle_service)
mpcg_set_warnings(mpcg_fault_loop)

add_executable(fault_proxy app/fault_proxy.cpp)
target_link_libraries(fault_proxy PRIVATE mpcg_faults mpcg_process nlohmann_json::nlohmann_json
                                          spdlog::spdlog)
mpcg_set_warnings(fault_proxy)
