# tests/network: two hosts on one machine (network namespaces the tests make
# and remove themselves) joined by --interface and --peers, and those flags'
# checks (label dds). DDS domains 70..79.
add_executable(net_peer net_peer.cpp)
target_link_libraries(net_peer PRIVATE mpcg_process CLI11::CLI11)
mpcg_set_warnings(net_peer)
set_target_properties(net_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

add_executable(test_network test_network.cpp)
target_link_libraries(test_network PRIVATE mpcg_process nlohmann_json::nlohmann_json
                                           GTest::gtest_main)
target_include_directories(test_network PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
target_compile_definitions(test_network PRIVATE MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
                                                MPCG_NET_PEER="$<TARGET_FILE:net_peer>")
add_dependencies(test_network mpcg guidance_server net_peer)
mpcg_set_warnings(test_network)
set_target_properties(test_network PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_network DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds TIMEOUT 90)
