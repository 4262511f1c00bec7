# The guidance service: missions, configurations and navigation messages in,
# yaw-rate references out, for a fleet of vehicles. No middleware inside;
# guidance_server/app wraps it in DDS.
add_library(mpcg_guidance_service src/guidance_service.cpp src/vehicle_session.cpp
                                  src/resume.cpp src/progress.cpp src/nav_backlog.cpp)
target_include_directories(mpcg_guidance_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_guidance_service PUBLIC mpcg_guidance mpcg_checks mpcg_messages
                                            PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json)
mpcg_set_warnings(mpcg_guidance_service)
