add_library(mpcg_navigation src/random.cpp src/position_sensor.cpp src/navigation_filter.cpp
                            src/navigation_source.cpp src/current_estimator.cpp
                            src/nav_frame.cpp src/position_gate.cpp)
target_include_directories(mpcg_navigation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_navigation PUBLIC mpcg_common mpcg_vehicle Eigen3::Eigen)
mpcg_set_warnings(mpcg_navigation)
