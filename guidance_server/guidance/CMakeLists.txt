add_library(mpcg_guidance src/guidance_law.cpp src/mpc_guidance.cpp src/baseline_guidance.cpp)
target_include_directories(mpcg_guidance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_guidance PUBLIC mpcg_common mpcg_path mpcg_mpc)
mpcg_set_warnings(mpcg_guidance)
