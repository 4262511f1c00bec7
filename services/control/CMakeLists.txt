add_library(mpcg_control src/pid.cpp src/low_level_controller.cpp)
target_include_directories(mpcg_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_control PUBLIC mpcg_common mpcg_vehicle)
mpcg_set_warnings(mpcg_control)
