add_library(mpcg_indices src/indices.cpp src/score.cpp src/survey.cpp)
target_include_directories(mpcg_indices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_indices PUBLIC mpcg_common)
mpcg_set_warnings(mpcg_indices)
