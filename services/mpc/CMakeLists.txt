# The MPC's settings and their checks, without the solver: what scenarios,
# message checks and processes that never solve need.
add_library(mpcg_mpc_settings src/mpc_settings.cpp)
target_include_directories(mpcg_mpc_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_mpc_settings PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_mpc_settings)

# The MPC: Radau collocation, the transcription, the Ipopt TNLP, the solver.
add_library(mpcg_mpc src/radau.cpp src/transcription.cpp src/mpc_nlp.cpp src/mpc_solver.cpp
                     src/quiet_cpu_timers.cpp)
target_include_directories(mpcg_mpc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_mpc PUBLIC mpcg_mpc_settings mpcg_common Eigen3::Eigen
                               PRIVATE PkgConfig::IPOPT)
mpcg_set_warnings(mpcg_mpc)

# MUMPS's save-size estimate, replaced (include/mpcg/mpc/detail/mumps_save_estimate.hpp).
# Nothing calls it from mpcg's code, so it is not left in the static library
# (where the linker would drop it) but linked into every executable that uses
# the MPC, and exported so that libdmumps' calls resolve to it.
add_library(mpcg_mumps_save_estimate OBJECT src/mumps_save_estimate.cpp)
target_include_directories(mpcg_mumps_save_estimate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
mpcg_set_warnings(mpcg_mumps_save_estimate)
target_sources(mpcg_mpc INTERFACE $<TARGET_OBJECTS:mpcg_mumps_save_estimate>)
target_link_options(
  mpcg_mpc INTERFACE
  "LINKER:--export-dynamic-symbol=__dmumps_save_restore_MOD_dmumps_compute_memory_save")
target_link_libraries(mpcg_mpc PUBLIC ${CMAKE_DL_LIBS})
