# A scenario: mission, vehicle, environment and guidance settings, with the
# one table of keys that the command line and YAML files share. Settings
# only: nothing here runs a solver, so every process can read a scenario.
add_library(mpcg_scenario src/scenario.cpp src/scenario_config.cpp)
target_include_directories(mpcg_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_scenario PUBLIC mpcg_mpc_settings mpcg_guidance_settings mpcg_control
                                           mpcg_navigation mpcg_path mpcg_vehicle
                                           CLI11::CLI11 yaml-cpp)
mpcg_set_warnings(mpcg_scenario)
