#!/usr/bin/env bash
# Builds everything and runs the whole test suite; the last lines are
# ctest's own summary ("100% tests passed, 0 tests failed out of N").
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
cd build
ctest --output-on-failure --timeout 900 "$@"
