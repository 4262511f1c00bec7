# tests/ros2: guidance_server's ROS 2 profile (docs/ros2.md) against ROS 2
# nodes the project did not write: plain Cyclone DDS C and plain Fast DDS
# participants on the generated ROS message types, not mpcg_dds's
# publish/subscribe layer (mpcg_dds is linked only for
# cyclone_loopback_config(), the loopback configuration text). Loopback
# only; fixed domains 150..157 (test_ros2_node.cpp) and 158..159
# (test_ros2_processes.cpp: the environment, bad flags and
# low_level_controller --ros2, through the project's own layer), outside
# every other suite's.
add_executable(test_ros2 test_ros2_node.cpp)
target_link_libraries(test_ros2 PRIVATE mpcg_idl_cyclone mpcg_idl_fastdds mpcg_dds mpcg_process
                                        nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_ros2 PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:guidance_server>")
target_include_directories(test_ros2 PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
add_dependencies(test_ros2 guidance_server)
mpcg_set_warnings(test_ros2)
set_target_properties(test_ros2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_ros2 DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros2 TIMEOUT 300)

add_executable(test_ros2_processes test_ros2_processes.cpp)
target_link_libraries(test_ros2_processes PRIVATE mpcg_ros2 mpcg_process mpcg_control mpcg_scenario
                                                  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_ros2_processes PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:guidance_server>")
target_include_directories(test_ros2_processes PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
add_dependencies(test_ros2_processes guidance_server low_level_controller)
mpcg_set_warnings(test_ros2_processes)
set_target_properties(test_ros2_processes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_ros2_processes DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros2 TIMEOUT 120)
