add_library(mpcg_simulation src/closed_loop.cpp src/run_output.cpp src/log_reader.cpp
                            src/run_summary.cpp)
target_include_directories(mpcg_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_simulation PUBLIC mpcg_scenario mpcg_guidance mpcg_vehicle mpcg_control
                                             mpcg_indices mpcg_navigation
                                             nlohmann_json::nlohmann_json)
mpcg_set_warnings(mpcg_simulation)
