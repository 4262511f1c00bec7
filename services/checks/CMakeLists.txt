# Semantic checks of received messages (finite numbers, ranges, usable
# missions and configurations): what the wire-format bound checks of
# services/dds leave to the processes. Plain C++, no middleware.
add_library(mpcg_checks src/message_checks.cpp)
target_include_directories(mpcg_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_checks PUBLIC mpcg_messages mpcg_path mpcg_mpc_settings
                                          mpcg_navigation)
mpcg_set_warnings(mpcg_checks)
