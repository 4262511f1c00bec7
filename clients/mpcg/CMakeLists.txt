# The command implementations live in a library so the tests can drive them.
add_library(mpcg_cli scenario_config.cpp simulate_command.cpp bench_command.cpp)
target_include_directories(mpcg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpcg_cli PUBLIC mpcg_simulation CLI11::CLI11 yaml-cpp spdlog::spdlog)
mpcg_set_warnings(mpcg_cli)

add_executable(mpcg main.cpp)
target_link_libraries(mpcg PRIVATE mpcg_cli)
mpcg_set_warnings(mpcg)
