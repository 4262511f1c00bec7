# The low_level_controller process: LowLevelService behind DDS.
add_executable(low_level_controller main.cpp)
target_link_libraries(low_level_controller PRIVATE mpcg_low_level_service mpcg_scenario mpcg_process
                                                   spdlog::spdlog)
mpcg_set_warnings(low_level_controller)
