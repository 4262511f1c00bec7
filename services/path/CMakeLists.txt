add_library(mpcg_path src/line.cpp src/path.cpp src/path_follower.cpp)
target_include_directories(mpcg_path PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_path PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_path)
