# tests/security: DDS Security on both vendors (label `security`). The test
# CA is made at test time by scripts/make-test-ca.sh into the build tree (a
# ctest fixture every test requires); nothing generated is committed.
# Domains 200-205 and 209: 200-201 secure lock-step runs with probes, 202-203
# cross-vendor runs, 204-205 handshake direction, 209 a tie of two secure
# Fast DDS servers; 104 the provoked stall;
# 2, 3, 138 the per-vehicle partitions (test_security_partitions.cpp).
set(security_ca ${PROJECT_BINARY_DIR}/tests/security-ca)
add_test(NAME security.make_ca
         COMMAND sh -c "rm -rf '${security_ca}' && '${PROJECT_SOURCE_DIR}/scripts/make-test-ca.sh' '${security_ca}'")
set_tests_properties(security.make_ca PROPERTIES FIXTURES_SETUP security_ca LABELS security
                                                 TIMEOUT 240)

add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE mpcg_process CLI11::CLI11 nlohmann_json::nlohmann_json)
mpcg_set_warnings(security_probe)
set_target_properties(security_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

find_package(OpenSSL REQUIRED)  # the certificates' subject hashes
add_executable(partition_peer partition_peer.cpp)
target_link_libraries(partition_peer PRIVATE mpcg_process CLI11::CLI11 nlohmann_json::nlohmann_json)
mpcg_set_warnings(partition_peer)
set_target_properties(partition_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

add_executable(test_security test_security.cpp test_security_partitions.cpp)
target_link_libraries(test_security PRIVATE mpcg_process nlohmann_json::nlohmann_json
                                            OpenSSL::Crypto GTest::gtest_main)
target_include_directories(test_security PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
target_compile_definitions(test_security PRIVATE
  MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
  MPCG_PROBE="$<TARGET_FILE:security_probe>"
  MPCG_PARTITION_PEER="$<TARGET_FILE:partition_peer>"
  MPCG_SECURITY_CA="${security_ca}")
add_dependencies(test_security mpcg guidance_server low_level_controller vehicle_sim security_probe
                 partition_peer)
mpcg_set_warnings(test_security)
set_target_properties(test_security PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(test_security DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS security FIXTURES_REQUIRED security_ca TIMEOUT 240)

# The stall provoked (a handshake Final dropped by an iptables rule on
# domain 104) and the recovery; starts processes, needs root for iptables.
add_executable(test_secure_stall test_secure_stall.cpp)
target_link_libraries(test_secure_stall PRIVATE mpcg_process nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
target_include_directories(test_secure_stall PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_secure_stall PRIVATE
  MPCG_BIN_DIR="$<TARGET_FILE_DIR:mpcg>"
  MPCG_SECURITY_CA="${security_ca}")
add_dependencies(test_secure_stall mpcg guidance_server low_level_controller vehicle_sim)
mpcg_set_warnings(test_secure_stall)
set_target_properties(test_secure_stall PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# One test case: registered directly, so that it carries both labels.
add_test(NAME SecureStall.RecoversFromALostHandshakeFinal COMMAND test_secure_stall)
set_tests_properties(SecureStall.RecoversFromALostHandshakeFinal PROPERTIES
                     LABELS "security;system" FIXTURES_REQUIRED security_ca TIMEOUT 240)
