# The fault_proxy process: FaultChannel between two DDS domains.
add_executable(fault_proxy main.cpp)
target_link_libraries(fault_proxy PRIVATE mpcg_faults mpcg_process nlohmann_json::nlohmann_json
                                          spdlog::spdlog)
mpcg_set_warnings(fault_proxy)
