add_library(mpcg_common src/input_error.cpp src/parse.cpp src/suggest.cpp src/files.cpp
                        src/range.cpp)
target_include_directories(mpcg_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
mpcg_set_warnings(mpcg_common)
