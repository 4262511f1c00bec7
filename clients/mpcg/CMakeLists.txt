# The command implementations live in a library so the tests can drive them.
add_library(mpcg_cli simulate_command.cpp bench_command.cpp tune_command.cpp
                     compare_command.cpp compare_common.cpp survey_suite.cpp
                     survey_command.cpp evaluate_command.cpp plot_command.cpp)
target_include_directories(mpcg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpcg_cli PUBLIC mpcg_simulation mpcg_tuning CLI11::CLI11 yaml-cpp spdlog::spdlog)
mpcg_set_warnings(mpcg_cli)
# mpcg compare draws its figures with this script (skipped without matplotlib).
set_source_files_properties(compare_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "MPCG_PLOT_SCRIPT=\"${PROJECT_SOURCE_DIR}/clients/plot/compare_plots.py\";MPCG_SURVEY_PLOT_SCRIPT=\"${PROJECT_SOURCE_DIR}/clients/plot/survey_plots.py\"")
# mpcg plot (and --plot) draws a run's figures with this one.
set_source_files_properties(plot_command.cpp PROPERTIES COMPILE_DEFINITIONS
  MPCG_RUN_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/clients/plot/run_plots.py")
# mpcg tune plot draws its figures with this one.
set_source_files_properties(tune_command.cpp PROPERTIES COMPILE_DEFINITIONS
  MPCG_TUNE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/clients/plot/tune_plots.py")

# The commands that talk to the DDS system: kept out of mpcg_cli so that
# the in-process commands and their tests do not link the middleware.
add_library(mpcg_system_cli mission_command.cpp record_command.cpp monitor_command.cpp
                            launch_command.cpp ros2_record.cpp record_log.cpp)
target_link_libraries(mpcg_system_cli PUBLIC mpcg_cli mpcg_process mpcg_checks mpcg_ros2
                                      nlohmann_json::nlohmann_json)
mpcg_set_warnings(mpcg_system_cli)

add_executable(mpcg main.cpp)
target_link_libraries(mpcg PRIVATE mpcg_cli mpcg_system_cli)
mpcg_set_warnings(mpcg)

# mpcg view (docs/view.md): cpp-httplib, and the page the build lays out.
if(MPCG_BUILD_VIEW)
  add_subdirectory(${PROJECT_SOURCE_DIR}/clients/view ${PROJECT_BINARY_DIR}/clients/view)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_library(mpcg_view_cli view_command.cpp view_fleet.cpp view_replay.cpp view_ros2.cpp
              view_server.cpp)
  target_link_libraries(mpcg_view_cli PUBLIC mpcg_system_cli PkgConfig::HTTPLIB)
  target_compile_definitions(mpcg_view_cli PRIVATE MPCG_VIEW_WEB_DIR="${MPCG_VIEW_WEB_DIR}")
  add_dependencies(mpcg_view_cli mpcg_view_web)
  mpcg_set_warnings(mpcg_view_cli)
  target_link_libraries(mpcg PRIVATE mpcg_view_cli)
  target_compile_definitions(mpcg PRIVATE MPCG_WITH_VIEW)
endif()
