# The two-stage automatic MPC tuning (paper section IV.B-C): grids, the
# parallel runner, scoring, the shard/merge files, the report and the figure runs.
add_library(mpcg_tuning src/config.cpp src/plan.cpp src/runner.cpp src/ranking.cpp
                        src/tuner.cpp src/results_io.cpp src/files.cpp src/report.cpp
                        src/figures.cpp)
target_include_directories(mpcg_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_tuning PUBLIC mpcg_simulation yaml-cpp nlohmann_json::nlohmann_json)
mpcg_set_warnings(mpcg_tuning)
