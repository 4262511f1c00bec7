include(GoogleTest)

# mpcg_add_unit_test(NAME SOURCES... LIBS ...): one GoogleTest executable,
# each TEST registered with ctest on its own.
function(mpcg_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  mpcg_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

mpcg_add_unit_test(test_common SOURCES unit/test_angles.cpp unit/test_input_error.cpp LIBS mpcg_common)
mpcg_add_unit_test(test_vehicle SOURCES unit/test_kinematic_model.cpp unit/test_dynamic_model.cpp LIBS mpcg_vehicle)
mpcg_add_unit_test(test_control SOURCES unit/test_pid.cpp unit/test_low_level_controller.cpp LIBS mpcg_control)
mpcg_add_unit_test(test_indices SOURCES unit/test_indices.cpp unit/test_score.cpp LIBS mpcg_indices)
