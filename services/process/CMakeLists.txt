# What the processes and clients share. Without middleware: the stop flag,
# the monotonic clock, the wake-up and child processes (the launcher and the
# system tests start processes with it) ...
add_library(mpcg_process_runtime src/runtime.cpp src/child_process.cpp src/command_line.cpp)
target_include_directories(mpcg_process_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_process_runtime PUBLIC mpcg_common CLI11::CLI11)
# --version of every binary: the one version, CMake's project(VERSION).
set_source_files_properties(src/command_line.cpp PROPERTIES COMPILE_DEFINITIONS
                            MPCG_VERSION="${PROJECT_VERSION}")
mpcg_set_warnings(mpcg_process_runtime)

# ... and on DDS: the common flags, the participant, streaming QoS, message
# time and the Status heartbeat.
add_library(mpcg_process src/process_options.cpp src/standby.cpp src/match_watch.cpp
                         src/reader_pacing.cpp)
target_include_directories(mpcg_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_process PUBLIC mpcg_process_runtime mpcg_dds mpcg_checks CLI11::CLI11
                                   PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_process)
