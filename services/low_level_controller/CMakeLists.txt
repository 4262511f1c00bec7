# The low-level controller side: the service (references and navigation in,
# actuator commands out, a safe hold when references go stale) and the
# low_level_controller process that wraps it in DDS.
add_library(mpcg_low_level_service src/low_level_service.cpp)
target_include_directories(mpcg_low_level_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_low_level_service PUBLIC mpcg_control mpcg_checks mpcg_messages
                                             PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_low_level_service)

add_executable(low_level_controller app/main.cpp)
target_link_libraries(low_level_controller PRIVATE mpcg_low_level_service mpcg_process mpcg_cli spdlog::spdlog)
mpcg_set_warnings(low_level_controller)
