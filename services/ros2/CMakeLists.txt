# The ROS 2 profile (docs/ros2.md): namespaces and topic names, the
# conversions between ROS 2 messages and the project's own with their
# checks, /diagnostics, and ROS 2 parameters files. Plain C++, no
# middleware: the processes' ROS 2 adapters publish what it returns.
add_library(mpcg_ros2 src/profile.cpp src/diagnostics.cpp src/parameters.cpp)
target_include_directories(mpcg_ros2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_ros2 PUBLIC mpcg_messages mpcg_checks mpcg_scenario mpcg_common)
mpcg_set_warnings(mpcg_ros2)
