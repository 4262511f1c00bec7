#!/usr/bin/env bash
# The main job: the paper's closed-loop guidance simulation (section IV,
# Fig. 2a/2b) at its chosen setting, Tp = 30 s, Nsteps = 10, for both
# initial conditions (d0 = 0 and 5 m, beta0 = pi). Prints the indices and
# writes log.csv and summary.json under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
for d0 in 0 5; do
  ./build/bin/mpcg simulate --Tp 30 --Nsteps 10 --Kd 1 --Kbeta 0.001 --Kdint 0.01 \
    --d0 "$d0" --out "out/paper-d0-$d0"
  echo
done
