# Which law flies a mission and the baselines' parameters (no solver) ...
add_library(mpcg_guidance_settings src/guidance_settings.cpp)
target_include_directories(mpcg_guidance_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_guidance_settings PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_guidance_settings)

# ... and the laws themselves: navigation in, a yaw-rate or heading reference out.
add_library(mpcg_guidance src/guidance_law.cpp src/mpc_guidance.cpp src/baseline_guidance.cpp
                          src/make_guidance.cpp)
target_include_directories(mpcg_guidance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_guidance PUBLIC mpcg_guidance_settings mpcg_common mpcg_path mpcg_mpc
                                           mpcg_navigation)
mpcg_set_warnings(mpcg_guidance)
