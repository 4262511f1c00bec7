cmake_minimum_required(VERSION 3.22)
project(mpcg VERSION 0.1.0 DESCRIPTION "Model predictive guidance for underactuated marine vehicles" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin, every library in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(MPCG_BUILD_TESTS "Build the unit and integration tests" ON)
option(MPCG_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# mpcg view (docs/view.md) needs cpp-httplib, and npm at build time for its
# page; the container images leave it out.
option(MPCG_BUILD_VIEW "Build mpcg view, the live web view, and its browser tests" ON)
option(MPCG_DOCKER_TESTS "Build images and run docker-compose with Podman (root, slow)" OFF)
option(MPCG_FUZZ_TESTS "Run scripts/fuzz.sh (its own clang build, 60 s a target) as a test" OFF)
# libFuzzer targets (tests/fuzz); needs clang and sanitizer flags on the whole
# tree, so use its own build directory: scripts/fuzz.sh sets it all up.
option(MPCG_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MpcgWarnings)
if(MPCG_FUZZ)
  include(MpcgFuzz)  # sanitiser flags for the whole tree, before any target
endif()
include(MpcgDependencies)

# The libraries, bottom-up (docs/architecture.md): each depends only on
# those above it in this list, and none of them has a process inside.
add_subdirectory(services/common)      # angles, InputError, parsing text
add_subdirectory(services/vehicle)     # vehicle models (eqs. 4-6, surge/yaw dynamics), RK4
add_subdirectory(services/path)        # lines from waypoints, lawnmowers, leg switching
add_subdirectory(services/indices)     # performance indices, scaling and score
add_subdirectory(services/mpc)         # the MPC: settings; Radau collocation solved by Ipopt
add_subdirectory(services/guidance)    # guidance laws: the MPC's and the baselines
add_subdirectory(services/control)     # low-level PID controllers
add_subdirectory(services/navigation)  # position sensors, the navigation filter, what is measured
add_subdirectory(services/scenario)    # a scenario's settings, YAML and flag keys
add_subdirectory(services/simulation)  # the in-process closed loop and its run files
add_subdirectory(services/tuning)      # two-stage MPC tuning: grids, parallel runs, report
add_subdirectory(idl)                  # the DDS topic types, both vendors' generated code
add_subdirectory(services/dds)         # messages (no middleware) and the pub/sub layer
add_subdirectory(services/checks)      # semantic checks of received messages
add_subdirectory(services/ros2)        # the ROS 2 profile: names, conversions, diagnostics
add_subdirectory(services/process)     # what the DDS processes share: flags, participant, status
# The processes: each a service (no middleware) and a thin DDS app.
add_subdirectory(guidance_server)
add_subdirectory(low_level_controller)
add_subdirectory(vehicle_sim)
add_subdirectory(fault_proxy)
add_subdirectory(clients)              # the mpcg command line and integrators' examples

if(MPCG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
