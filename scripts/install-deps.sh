#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and plot.
# Idempotent: does nothing (quickly) when everything is already there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  coinor-libipopt-dev libeigen3-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  cyclonedds-dev cyclonedds-tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  openssl libssl-dev
  iptables  # tests/security SecureStall drops one handshake datagram on loopback
  python3 python3-matplotlib python3-numpy
)
# mpcg view (docs/view.md): cpp-httplib, Chromium for its browser tests, and
# npm for its page: Debian's, unless a node that ships its own npm is there
# already (Debian's npm package would conflict with it). MPCG_VIEW_DEPS=OFF
# leaves them out (the container images, built with -DMPCG_BUILD_VIEW=OFF).
if [[ ${MPCG_VIEW_DEPS:-ON} != OFF ]]; then
  packages+=(libcpp-httplib-dev chromium)
  command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
as_root=()
[[ $(id -u) -eq 0 ]] || as_root=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
