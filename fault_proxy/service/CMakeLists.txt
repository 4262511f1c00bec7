# The fault-injecting channel behind fault_proxy (drops, duplicates, delays,
# reorders, outages, position jumps): plain C++, no middleware. The system
# tests' in-process fault loop (tests/support) puts the same channel in front
# of the guidance.
add_library(mpcg_faults src/fault_channel.cpp)
target_include_directories(mpcg_faults PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_faults PUBLIC mpcg_messages mpcg_navigation mpcg_common)
mpcg_set_warnings(mpcg_faults)
