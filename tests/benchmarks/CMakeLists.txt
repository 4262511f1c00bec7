add_executable(bench_mpc bench_mpc.cpp)
target_link_libraries(bench_mpc PRIVATE mpcg_simulation benchmark::benchmark)
mpcg_set_warnings(bench_mpc)

# Process benchmarks: they start build/bin/guidance_server
# and print tables; run by hand, never as tests. Loopback, domains 220..232.
foreach(bench bench_dds_latency bench_fleet)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE mpcg_process mpcg_ros2 Threads::Threads)
  target_compile_definitions(${bench} PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:guidance_server>")
  add_dependencies(${bench} guidance_server)
  mpcg_set_warnings(${bench})
endforeach()

# The capacity flood of docs/reliability.md: a plain Cyclone participant
# (tests/system/plain_flood_writer.hpp) beside one real vehicle; by hand.
add_executable(bench_capacity_flood bench_capacity_flood.cpp)
target_link_libraries(bench_capacity_flood PRIVATE mpcg_process mpcg_idl_cyclone
                                                   nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(bench_capacity_flood PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>")
target_include_directories(bench_capacity_flood PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(bench_capacity_flood mpcg guidance_server low_level_controller)
mpcg_set_warnings(bench_capacity_flood)
set_target_properties(bench_capacity_flood PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
