# tests/dds: the publish/subscribe layer on each vendor and across vendors,
# loopback only. Each test uses its own DDS domain (ids 100..199, and
# 56..59 for test_dds_health.cpp, see
# docs/dds.md), so ctest -j runs them side by side.
add_executable(test_dds
  test_dds_basics.cpp
  test_dds_roundtrip.cpp
  test_dds_cross_vendor.cpp
  test_dds_events.cpp
  test_dds_ros2.cpp
  test_dds_health.cpp
  test_dds_ownership.cpp
  test_dds_partitions.cpp)
target_link_libraries(test_dds PRIVATE mpcg_dds mpcg_process_runtime GTest::gtest_main)
# A reference writer in a process of its own, killed by test_dds_ownership.
add_executable(ownership_peer ownership_peer.cpp)
target_link_libraries(ownership_peer PRIVATE mpcg_dds)
mpcg_set_warnings(ownership_peer)
set_target_properties(ownership_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(test_dds ownership_peer)
target_compile_definitions(test_dds PRIVATE
                           MPCG_OWNERSHIP_PEER="$<TARGET_FILE:ownership_peer>")
mpcg_set_warnings(test_dds)
set_target_properties(test_dds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_dds DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds TIMEOUT 60)
