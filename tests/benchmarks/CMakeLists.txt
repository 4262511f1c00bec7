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
