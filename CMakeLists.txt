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

# Components, bottom-up: each is a plain C++ library with no DDS inside.
add_subdirectory(services/common)      # angles, errors, validation helpers
add_subdirectory(vehicle_sim)          # vehicle models and the integrator
add_subdirectory(services/control)     # low-level PID controllers
add_subdirectory(guidance_server)      # line geometry, MPC (Ipopt + collocation), guidance laws
add_subdirectory(services/indices)     # performance indices, scaling and score
add_subdirectory(idl)
add_subdirectory(services/dds)
add_subdirectory(services/navigation)  # position sensors (GPS, USBL) and the navigation filter
add_subdirectory(services/simulation)  # the in-process closed loop and its run files
add_subdirectory(services/tuning)      # two-stage MPC tuning: grids, parallel runs, report
# The DDS system: plain services (no middleware), then the thin processes.
add_subdirectory(services/checks)                # semantic checks of received messages
add_subdirectory(guidance_server/service)        # GuidanceService: a fleet's guidance sessions
add_subdirectory(services/low_level_controller)  # LowLevelService and the low_level_controller process
add_subdirectory(vehicle_sim/service)            # VehicleSimulator: the simulated vehicle
add_subdirectory(services/process)               # flags, heartbeat, child processes
add_subdirectory(guidance_server/server)         # the guidance_server process
add_subdirectory(vehicle_sim/app)                # the vehicle_sim process
add_subdirectory(services/faults)                # fault-injecting channel, loop and proxy
add_subdirectory(clients)              # the mpcg command-line front end

if(MPCG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
