add_executable(bench_mpc bench_mpc.cpp)
target_link_libraries(bench_mpc PRIVATE mpcg_simulation benchmark::benchmark)
mpcg_set_warnings(bench_mpc)
