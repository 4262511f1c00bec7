include(GoogleTest)

# mpcg_add_unit_test(NAME SOURCES... LIBS ...): one GoogleTest executable,
# each TEST registered with ctest on its own.
function(mpcg_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  mpcg_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# mpcg_add_integration_test(NAME SOURCE LIBS ... [RUNS_MPCG] [DEFINITIONS ...]):
# RUNS_MPCG builds the mpcg binary first and tells the test where it is.
function(mpcg_add_integration_test name source)
  cmake_parse_arguments(ARG "RUNS_MPCG" "" "LIBS;DEFINITIONS" ${ARGN})
  add_executable(${name} integration/${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  if(ARG_RUNS_MPCG)
    target_compile_definitions(${name} PRIVATE MPCG_BINARY="$<TARGET_FILE:mpcg>")
    add_dependencies(${name} mpcg)
  endif()
  mpcg_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
endfunction()

mpcg_add_unit_test(test_common SOURCES unit/test_angles.cpp unit/test_input_error.cpp LIBS mpcg_common)
mpcg_add_unit_test(test_vehicle SOURCES unit/test_kinematic_model.cpp unit/test_dynamic_model.cpp LIBS mpcg_vehicle)
mpcg_add_unit_test(test_control SOURCES unit/test_pid.cpp unit/test_low_level_controller.cpp LIBS mpcg_control)
mpcg_add_unit_test(test_indices SOURCES unit/test_indices.cpp unit/test_score.cpp LIBS mpcg_indices)
mpcg_add_unit_test(test_survey_metrics SOURCES unit/test_survey_metrics.cpp LIBS mpcg_indices)
mpcg_add_unit_test(test_path SOURCES unit/test_path.cpp unit/test_path_arcs.cpp LIBS mpcg_path)
mpcg_add_unit_test(test_mpc SOURCES unit/test_radau.cpp unit/test_transcription.cpp unit/test_mpc_solver.cpp
                   unit/test_mpc_path_model.cpp LIBS mpcg_mpc)
# The solver-internals replacements: their headers are private to mpcg_mpc.
if(MPCG_IPOPT_INTERPOSERS)
  mpcg_add_unit_test(test_ipopt_interposers SOURCES unit/test_ipopt_interposers.cpp LIBS mpcg_mpc)
  target_include_directories(test_ipopt_interposers PRIVATE ${PROJECT_SOURCE_DIR}/services/mpc/src)
endif()
mpcg_add_unit_test(test_guidance SOURCES unit/test_mpc_guidance.cpp LIBS mpcg_guidance)
mpcg_add_unit_test(test_tuning SOURCES unit/test_tuning.cpp LIBS mpcg_tuning)
mpcg_add_unit_test(test_scenario_presets SOURCES unit/test_scenario_presets.cpp LIBS mpcg_scenario)
# Issue 16 items 7-8: the scenario ranges, YAML duplicates, --help and suggestions.
mpcg_add_unit_test(test_cli_ranges SOURCES unit/test_cli_ranges.cpp
                   LIBS mpcg_scenario mpcg_process_runtime)
target_compile_definitions(test_cli_ranges PRIVATE MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mpcg_add_unit_test(test_navigation SOURCES unit/test_navigation.cpp unit/test_current_estimator.cpp
                   unit/test_nav_frame.cpp unit/test_position_gate.cpp
                   LIBS mpcg_navigation)
mpcg_add_unit_test(test_baseline_guidance SOURCES unit/test_baseline_guidance.cpp LIBS mpcg_guidance)
mpcg_add_unit_test(test_log_reader SOURCES unit/test_log_reader.cpp LIBS mpcg_simulation)
mpcg_add_unit_test(test_marked_rows SOURCES unit/test_marked_rows.cpp LIBS mpcg_simulation)
mpcg_add_unit_test(test_messages SOURCES unit/test_messages.cpp LIBS mpcg_checks)
mpcg_add_unit_test(test_guidance_service SOURCES unit/test_guidance_service.cpp LIBS mpcg_guidance_service)
mpcg_add_unit_test(test_guidance_capacity SOURCES unit/test_guidance_capacity.cpp LIBS mpcg_guidance_service)
mpcg_add_unit_test(test_nav_backlog SOURCES unit/test_nav_backlog.cpp LIBS mpcg_guidance_service)
mpcg_add_unit_test(test_low_level_service SOURCES unit/test_low_level_service.cpp LIBS mpcg_low_level_service)
mpcg_add_unit_test(test_message_checks SOURCES unit/test_message_checks.cpp LIBS mpcg_checks)
# Issue 17 items 1, 7: every topic number within the ranges the command line uses.
mpcg_add_unit_test(test_topic_ranges SOURCES unit/test_topic_ranges.cpp
                   LIBS mpcg_checks mpcg_scenario)
mpcg_add_unit_test(test_vehicle_simulator SOURCES unit/test_vehicle_simulator.cpp LIBS mpcg_vehicle_service)
mpcg_add_unit_test(test_ros2_profile SOURCES unit/test_ros2_profile.cpp LIBS mpcg_ros2)
mpcg_add_unit_test(test_fault_channel SOURCES unit/test_fault_channel.cpp LIBS mpcg_faults)
mpcg_add_unit_test(test_standby SOURCES unit/test_standby.cpp LIBS mpcg_process)
mpcg_add_unit_test(test_match_watch SOURCES unit/test_match_watch.cpp LIBS mpcg_process)
add_subdirectory(dds)

# The layering of docs/architecture.md, on the sources and the binaries.
add_test(NAME layers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/check-layers.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:vehicle_sim>)
set_tests_properties(layers PROPERTIES LABELS unit)

# Faults under load in one process (label faults, in the default run): the
# processes' services on a simulated clock with a FaultChannel in between.
add_library(mpcg_fault_loop STATIC support/fault_loop.cpp)
target_include_directories(mpcg_fault_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mpcg_fault_loop PUBLIC mpcg_faults mpcg_scenario mpcg_checks
                                      PRIVATE mpcg_guidance_service mpcg_low_level_service
                                              mpcg_vehicle_service)
mpcg_set_warnings(mpcg_fault_loop)
add_executable(test_faults faults/test_faults_in_process.cpp)
target_link_libraries(test_faults PRIVATE mpcg_fault_loop GTest::gtest_main)
mpcg_set_warnings(test_faults)
set_target_properties(test_faults PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_faults DISCOVERY_TIMEOUT 60 PROPERTIES LABELS faults TIMEOUT 300)

# Integration: the closed loop, the command line, the paper's experiments.
mpcg_add_integration_test(test_closed_loop test_closed_loop.cpp LIBS mpcg_simulation)
mpcg_add_integration_test(test_cli test_cli.cpp LIBS nlohmann_json::nlohmann_json RUNS_MPCG)
mpcg_add_integration_test(test_cli_plot test_cli_plot.cpp LIBS nlohmann_json::nlohmann_json
                          RUNS_MPCG)
# Issue 16 items 7-8 as a user meets them; runs the four binaries.
mpcg_add_integration_test(test_cli_inputs test_cli_inputs.cpp RUNS_MPCG
                          DEFINITIONS MPCG_VERSION="${PROJECT_VERSION}"
                                      MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_inputs guidance_server low_level_controller vehicle_sim)
# Issue 17 item 1: horizons, durations and sample times no run can afford.
mpcg_add_integration_test(test_cli_limits test_cli_limits.cpp RUNS_MPCG)
mpcg_add_integration_test(test_estimate_wire test_estimate_wire.cpp
                          LIBS mpcg_guidance_service mpcg_simulation)
mpcg_add_integration_test(test_experiments test_experiments.cpp LIBS mpcg_simulation
                          DEFINITIONS MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mpcg_add_integration_test(test_cli_experiments test_cli_experiments.cpp
                          LIBS nlohmann_json::nlohmann_json RUNS_MPCG)
mpcg_add_integration_test(test_cli_survey test_cli_survey.cpp
                          LIBS nlohmann_json::nlohmann_json RUNS_MPCG
                          DEFINITIONS MPCG_MINI_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/integration/data/mini-suite.yaml")
# The out-of-tree build of the integrator's example, as docs/integration.md
# writes it down (idlc and cc, a few seconds).
add_test(NAME nav_feeder_out_of_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/nav_feeder_out_of_tree.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/nav-feeder-out-of-tree)
set_tests_properties(nav_feeder_out_of_tree PROPERTIES LABELS integration TIMEOUT 120)

add_subdirectory(system)  # the DDS processes together (label system)
add_subdirectory(ros2)  # guidance_server --ros2 against plain ROS 2 nodes (label ros2)
add_subdirectory(security)  # DDS Security on both vendors (label security)
add_subdirectory(network)  # two hosts in network namespaces: --interface, --peers (label dds)
if(MPCG_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets (label fuzz; scripts/fuzz.sh)
endif()
# The bounded fuzzing run as one test of this suite: scripts/fuzz.sh builds
# build-fuzz/ with clang and runs every target for MPCG_FUZZ_SECONDS (label
# fuzz; about 15 minutes on 2 cores).
if(MPCG_FUZZ_TESTS)
  set(MPCG_FUZZ_SECONDS 60 CACHE STRING "s per fuzz target in the fuzz_bounded test")
  add_test(NAME fuzz_bounded COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${MPCG_FUZZ_SECONDS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_bounded PROPERTIES LABELS fuzz TIMEOUT 3600 RUN_SERIAL TRUE)
endif()
if(MPCG_DOCKER_TESTS)
  add_subdirectory(docker)  # docker/ images + docker-compose via Podman (label docker)
endif()

if(MPCG_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)  # speed targets print numbers here; never timed tests
endif()

# The long runs (scripts/long-runs.sh) in short, on this build's Release
# binaries, no sanitizer build: 180 simulated s in lock-step and 45 s of real
# time with the memory and deadline checks (55 s measured; label long, domains
# 223-224). The full runs (one simulated hour under ASan/UBSan, 10 real
# minutes) are the script's, for CI.
add_test(NAME long_runs_quick
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/long-runs.sh --no-asan --bin-dir $<TARGET_FILE_DIR:mpcg>
                 --sim-seconds 180 --rt-seconds 45 --out ${PROJECT_BINARY_DIR}/long-runs-quick)
set_tests_properties(long_runs_quick PROPERTIES LABELS long TIMEOUT 300
                     ENVIRONMENT "MPCG_LONG_DOMAIN=223;MPCG_LONG_RSS_PERIOD=5")

if(MPCG_BUILD_VIEW)
  add_subdirectory(browser)  # mpcg view in Debian's chromium (label browser, docs/view.md)
endif()
