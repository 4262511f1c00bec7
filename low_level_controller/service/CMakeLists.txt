# The low-level controller's service: references and navigation in, actuator
# commands out, a safe hold when references go stale. No middleware.
add_library(mpcg_low_level_service src/low_level_service.cpp)
target_include_directories(mpcg_low_level_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_low_level_service PUBLIC mpcg_control mpcg_checks mpcg_messages
                                             PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_low_level_service)
