# The guidance_server process: GuidanceService behind DDS.
add_executable(guidance_server main.cpp)
target_link_libraries(guidance_server PRIVATE mpcg_guidance_service mpcg_scenario mpcg_process
                                              spdlog::spdlog)
mpcg_set_warnings(guidance_server)
