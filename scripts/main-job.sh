#!/usr/bin/env bash
# The main job, in three parts:
# 1. the DDS system: mission client, guidance_server, low_level_controller,
#    vehicle_sim and a recorder as separate processes on Cyclone DDS
#    (loopback), in lock-step simulation time, flying the default
#    lawnmower (4 survey legs of 20 m, 5 m apart, joined by 3 semicircle
#    turns: 10 segments) with the defaults (the mission preset); prints the
#    indices per segment and writes out/system-lawnmower/log.csv and
#    summary.json;
# 2. the paper's in-process closed-loop simulation (section IV, --preset
#    paper) at Tp = 30 s, Nsteps = 10, for d0 = 0 and 5 m; prints the
#    indices and writes out/paper-d0-*/ (log.csv, summary.json; no figure:
#    the paper's Fig. 2a/2b are drawn from a tuning, `mpcg tune` then
#    `mpcg tune plot`, docs/results.md);
# 3. the survey benchmark (below).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
# The job's own run directories, afresh: launch, record, compare and tune
# refuse an --out that holds a previous run's results.
rm -rf out/system-lawnmower out/paper-d0-0 out/paper-d0-5 out/survey
# A domain of its own, so the job does not meet a test run on this host.
./build/bin/mpcg launch --lockstep --dds cyclone --domain "${MPCG_DDS_DOMAIN:-99}" \
  --out out/system-lawnmower
echo
for d0 in 0 5; do
  ./build/bin/mpcg simulate --preset paper --Tp 30 --Nsteps 10 --Kd 1 --Kbeta 0.001 --Kdint 0.01 \
    --d0 "$d0" --out "out/paper-d0-$d0"
  echo
done
# 3. The survey benchmark (docs/survey.md): MPC, ILOS, LOS and LCF on the 40
#    lawnmower scenarios of config/survey.yaml in 2 worker processes; prints
#    the headline rows and the time it took, writes out/survey/.
survey_start=$(date +%s)
./build/bin/mpcg compare --suite config/survey.yaml --jobs 2 --out out/survey
echo "survey: $(($(date +%s) - survey_start)) s, report in out/survey/report.md"
