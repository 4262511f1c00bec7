add_library(mpcg_mpc src/radau.cpp src/mpc_settings.cpp src/transcription.cpp src/mpc_nlp.cpp
                     src/mpc_solver.cpp src/quiet_cpu_timers.cpp)
target_include_directories(mpcg_mpc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_mpc PUBLIC mpcg_common Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
mpcg_set_warnings(mpcg_mpc)
