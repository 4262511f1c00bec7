#!/usr/bin/env bash
# Installs the Debian packages (if missing), configures and builds the
# project into build/ (every executable in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
