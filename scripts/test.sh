#!/usr/bin/env bash
# Builds everything and runs the whole test suite; the last lines are
# ctest's own summary ("100% tests passed, 0 tests failed out of N").
#
# As root (CI, a fresh Debian 12 machine) the suite includes the container
# test (label docker: Podman, debootstrap and docker-compose, installed by the
# test itself; about 10 minutes). MPCG_DOCKER_TESTS=OFF leaves it out; as
# another user it is left out, since it needs root.
set -euo pipefail
cd "$(dirname "$0")/.."
docker_tests=${MPCG_DOCKER_TESTS:-ON}
if [[ $(id -u) -ne 0 ]]; then
  docker_tests=OFF
fi
MPCG_CMAKE_ARGS="-DMPCG_DOCKER_TESTS=$docker_tests" ./scripts/build.sh
cd build
ctest --output-on-failure --timeout 900 "$@"
