# What the DDS processes and clients share: common flags, participant,
# stop flag, Status heartbeat; and child processes for the launcher and the
# system tests.
add_library(mpcg_process src/process_options.cpp src/child_process.cpp)
target_include_directories(mpcg_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_process PUBLIC mpcg_dds mpcg_checks CLI11::CLI11 PRIVATE spdlog::spdlog)
mpcg_set_warnings(mpcg_process)
