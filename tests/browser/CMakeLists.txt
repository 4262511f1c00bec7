# The browser tests of mpcg view (docs/view.md): Debian's chromium, driven
# headless by playwright-core (from the view's npm modules: no browser
# download), loads the page beside a real-time `mpcg launch` (native and
# --ros2; a domain of 90-99), and of `mpcg view --replay` of an `mpcg compare` run. Screenshots and the
# processes' output go to the test's directory in the build tree.
find_program(MPCG_NODE node REQUIRED)
find_program(MPCG_CHROMIUM chromium)
if(NOT MPCG_CHROMIUM)
  set(MPCG_CHROMIUM /usr/bin/chromium)  # the test then says it is missing (scripts/install-deps.sh)
endif()
set(view_modules ${PROJECT_BINARY_DIR}/clients/view/npm/node_modules)
# Two build trees on one machine (other sessions, CI) must not share a domain.
string(MD5 build_hash "${PROJECT_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 2 build_hash_byte)
math(EXPR browser_domain "90 + 0x${build_hash_byte} % 10")

foreach(mode live live-ros2 replay)
  add_test(NAME browser_view_${mode}
           COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${view_modules}
                   ${MPCG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view_test.js ${mode}
                   --mpcg $<TARGET_FILE:mpcg> --chromium ${MPCG_CHROMIUM}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/${mode} --domain ${browser_domain})
  # RUN_SERIAL: a real-time run on 2 cores must not share them with the suite.
  set_tests_properties(browser_view_${mode} PROPERTIES LABELS browser TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()

# The viewer's store and replay without DDS or HTTP (label unit).
mpcg_add_unit_test(test_view_fleet SOURCES test_view_fleet.cpp LIBS mpcg_view_cli)
