#!/usr/bin/env bash
# Installs the Debian packages (if missing), configures and builds the
# project into build/ (every executable in build/bin/). MPCG_CMAKE_ARGS: more
# cmake -D options (scripts/test.sh sets MPCG_DOCKER_TESTS with it).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
# shellcheck disable=SC2086  # word splitting of the options is meant
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${MPCG_CMAKE_ARGS:-}
cmake --build build -j"$(nproc)"
