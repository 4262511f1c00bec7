add_library(mpcg_vehicle src/kinematic_model.cpp src/dynamic_model.cpp)
target_include_directories(mpcg_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_vehicle PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_vehicle)
