# The MPC's settings and their checks, without the solver: what scenarios,
# message checks and processes that never solve need.
add_library(mpcg_mpc_settings src/mpc_settings.cpp)
target_include_directories(mpcg_mpc_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_mpc_settings PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_mpc_settings)

# Two replacements of solver internals, each for the whole executable: Ipopt's
# getrusage CPU timers (src/quiet_cpu_timers.hpp) and MUMPS's save-size
# estimate (src/mumps_save_estimate.hpp). They rely on how Ipopt 3.11 and
# MUMPS 5.5 behave inside, so they are on by default only for those versions.
set(MPCG_MUMPS_VERSION "")
find_program(MPCG_DPKG_QUERY dpkg-query)
mark_as_advanced(MPCG_DPKG_QUERY)
if(MPCG_DPKG_QUERY)
  # Debian's sequential MUMPS, the one its Ipopt links (libdmumps_seq).
  execute_process(
    COMMAND ${MPCG_DPKG_QUERY} -W -f=\${Version} libmumps-seq-5.5
    OUTPUT_VARIABLE MPCG_MUMPS_VERSION
    ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
if(IPOPT_VERSION MATCHES "^3\\.11\\." AND MPCG_MUMPS_VERSION MATCHES "^5\\.5\\.")
  set(mpcg_interposers_default ON)
else()
  set(mpcg_interposers_default OFF)
endif()
option(MPCG_IPOPT_INTERPOSERS
       "Replace Ipopt 3.11's getrusage timers and MUMPS 5.5's save-size estimate"
       ${mpcg_interposers_default})
if(NOT mpcg_interposers_default)
  message(STATUS "mpcg: Ipopt '${IPOPT_VERSION}' and MUMPS '${MPCG_MUMPS_VERSION}' are not "
                 "Ipopt 3.11.x and MUMPS 5.5.x (libmumps-seq-5.5): the solver-internals "
                 "replacements are off by default (MPCG_IPOPT_INTERPOSERS=${MPCG_IPOPT_INTERPOSERS})")
endif()

# The MPC: Radau collocation, the transcription, the Ipopt TNLP, the solver.
add_library(mpcg_mpc src/radau.cpp src/transcription.cpp src/mpc_nlp.cpp src/mpc_solver.cpp
                     src/quiet_cpu_timers.cpp)
target_include_directories(mpcg_mpc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_mpc PUBLIC mpcg_mpc_settings mpcg_common Eigen3::Eigen
                               PRIVATE PkgConfig::IPOPT)
target_compile_definitions(mpcg_mpc PRIVATE MPCG_IPOPT_INTERPOSERS=$<BOOL:${MPCG_IPOPT_INTERPOSERS}>)
mpcg_set_warnings(mpcg_mpc)

# MUMPS's save-size estimate, replaced. Nothing calls it from mpcg's code, so
# it is not left in the static library (where the linker would drop it) but
# linked into every executable that uses the MPC, and exported so that
# libdmumps' calls resolve to it.
if(MPCG_IPOPT_INTERPOSERS)
  add_library(mpcg_mumps_save_estimate OBJECT src/mumps_save_estimate.cpp)
  mpcg_set_warnings(mpcg_mumps_save_estimate)
  target_sources(mpcg_mpc INTERFACE $<TARGET_OBJECTS:mpcg_mumps_save_estimate>)
  target_link_options(
    mpcg_mpc INTERFACE
    "LINKER:--export-dynamic-symbol=__dmumps_save_restore_MOD_dmumps_compute_memory_save")
  target_link_libraries(mpcg_mpc PUBLIC ${CMAKE_DL_LIBS})
endif()
