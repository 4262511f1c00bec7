# tests/system: the processes together on loopback (label `system`). Each
# test uses its own DDS domain, bounds every wait, and ends every child it
# started, also on failure. The domains are base + 0..9, the base one of
# 10, 20, ..., 80 picked from the build directory, so two build trees on one
# host running their suites at once rarely meet (tests/dds has 100-171).
# test_system_vehicle_faults.cpp uses the fixed domains 172..176.
# test_system_fault_proxy.cpp uses 215..216 (tests/faults).
# test_system_arcs.cpp uses the fixed domains 177..179.
# test_system_ros2.cpp uses the fixed domains 206..208.
# test_system_recording.cpp uses the fixed domains 210..211, 217..218 and 232.
# test_system_nav_frames.cpp uses the fixed domains 227 and 231.
# test_system_standby.cpp uses the fixed domain 224, test_system_late_standby.cpp
# 106 and 107.
# test_system_nav_feeder.cpp uses the fixed domain 219 (the fixed ones stay clear of
# the bases 10..89 above, which another build tree may pick).
add_executable(test_system test_system_lockstep.cpp test_system_faults.cpp
                           test_system_vehicle_faults.cpp test_system_fault_proxy.cpp
                           test_system_arcs.cpp test_system_ros2.cpp
                           test_system_recording.cpp test_system_nav_frames.cpp
                           test_system_nav_feeder.cpp test_system_standby.cpp
                           test_system_late_standby.cpp)
target_link_libraries(test_system PRIVATE mpcg_process nlohmann_json::nlohmann_json
                                          GTest::gtest_main)
string(MD5 build_hash "${PROJECT_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 2 build_hash_byte)
math(EXPR domain_base "10 + (0x${build_hash_byte} % 8) * 10")
target_compile_definitions(test_system PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
                                               MPCG_TEST_DOMAIN_BASE=${domain_base}
                                               MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_system mpcg guidance_server low_level_controller vehicle_sim nav_feeder
                 fault_proxy)
target_include_directories(test_system PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
mpcg_set_warnings(test_system)
set_target_properties(test_system PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_system DISCOVERY_TIMEOUT 60 PROPERTIES LABELS system TIMEOUT 300)

# gtest_discover_tests (CMake 3.25) passes no list through PROPERTIES:
# LABELS "system;dds" came out as the label system alone and cost the
# TIMEOUT after it. This file, which ctest reads after the discovered tests,
# gives the tests of `target` both labels.
function(mpcg_label_system_and_dds target)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${file} "if(${target}_TESTS)\n"
                     "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"system;dds\")\n"
                     "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()

# test_system_health.cpp: QoS mismatches and the monitor's staleness, on
# both vendors, fixed domains 8-9, 225-226, 228-229 and 102;
# test_system_position_gate.cpp: an outside NavState jump, domain 103. Its best-effort NavState writer is a
# plain Cyclone C / plain Fast DDS participant (plain_nav_writer.hpp), not
# mpcg_dds's layer, hence the generated types and the vendors' libraries.
add_executable(test_system_health test_system_health.cpp test_system_position_gate.cpp)
target_link_libraries(test_system_health PRIVATE mpcg_process mpcg_idl_cyclone mpcg_idl_fastdds
                                                 nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_system_health PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
                                                      MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_system_health mpcg guidance_server)
target_include_directories(test_system_health PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/, ros2/
mpcg_set_warnings(test_system_health)
set_target_properties(test_system_health PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_system_health DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
mpcg_label_system_and_dds(test_system_health)

# test_system_capacity.cpp: issue 17's flood of vehicle ids (a plain Cyclone
# C participant, plain_flood_writer.hpp) beside one real vehicle, with the
# server on Cyclone and on Fast DDS; fixed domains 4 and 5.
# test_system_session_return.cpp: a vehicle back after --session-timeout, domain 108.
add_executable(test_system_capacity test_system_capacity.cpp test_system_session_return.cpp)
target_link_libraries(test_system_capacity PRIVATE mpcg_process mpcg_idl_cyclone
                                                   nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_system_capacity PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
                                                        MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_system_capacity mpcg guidance_server low_level_controller)
target_include_directories(test_system_capacity PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
mpcg_set_warnings(test_system_capacity)
set_target_properties(test_system_capacity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# RUN_SERIAL: a flood takes a core. Its two cases side by side (ctest -j2)
# on a machine already at load 10 left the real vehicle 20 samples
# unanswered, beside another test 3 (the bound is 2).
gtest_discover_tests(test_system_capacity DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120
                                                                         RUN_SERIAL TRUE)
mpcg_label_system_and_dds(test_system_capacity)

# test_system_limits.cpp (issue 17 items 1, 7): out-of-range GuidanceConfig and
# Mission from a plain Cyclone C participant (plain_config_writer.hpp) beside
# a real vehicle; fixed domain 1.
add_executable(test_system_limits test_system_limits.cpp)
target_link_libraries(test_system_limits PRIVATE mpcg_process mpcg_idl_cyclone
                                                 nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_system_limits PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
                                                      MPCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_system_limits mpcg guidance_server low_level_controller vehicle_sim)
target_include_directories(test_system_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
mpcg_set_warnings(test_system_limits)
set_target_properties(test_system_limits PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_system_limits DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
mpcg_label_system_and_dds(test_system_limits)
