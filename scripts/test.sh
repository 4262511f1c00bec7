#!/usr/bin/env bash
# Builds everything and runs the whole test suite; the last lines are
# ctest's own summary ("100% tests passed, 0 tests failed out of N").
#
# The suite includes the bounded fuzzing run (label fuzz: scripts/fuzz.sh,
# its own clang build, 60 s a target, about 15 minutes) and, as root (CI, a
# fresh Debian 12 machine), the container test (label docker: Podman,
# debootstrap and docker-compose, installed by the test itself; about 10
# minutes). MPCG_SLOW_TESTS=OFF leaves both out, MPCG_DOCKER_TESTS=OFF or
# MPCG_FUZZ_TESTS=OFF one of them.
set -euo pipefail
cd "$(dirname "$0")/.."
slow=${MPCG_SLOW_TESTS:-ON}
docker_tests=${MPCG_DOCKER_TESTS:-$slow}
fuzz_tests=${MPCG_FUZZ_TESTS:-$slow}
if [[ $(id -u) -ne 0 ]]; then
  docker_tests=OFF  # podman, debootstrap: root only
fi
MPCG_CMAKE_ARGS="-DMPCG_DOCKER_TESTS=$docker_tests -DMPCG_FUZZ_TESTS=$fuzz_tests" ./scripts/build.sh
cd build
# A failed test runs once more, and counts as failed only if it fails again:
# the DDS system tests start real processes, and on a busy 2-core machine a
# secure cross-vendor handshake was seen to stall once in about ten runs
# (docs/security.md). A test that needed the second run is still listed in
# the output above the summary.
ctest --output-on-failure --timeout 900 --repeat until-pass:2 "$@"
