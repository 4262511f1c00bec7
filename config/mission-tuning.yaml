# The mission tuning that picked the mission preset's horizon and weights
# (docs/survey.md): every candidate flies the survey lawnmower in five
# conditions, and each index is averaged over the mission's legs and arcs.
#   build/bin/mpcg tune config/mission-tuning.yaml --out runs/mission-tuning
# Stage 1: 3 horizons x 2 interval counts x 5 missions = 30 runs; stage 2:
# 18 weight sets x 5 missions = 90 runs at the stage-1 pick.

objective: mission

# The survey of config/survey.yaml: 4 legs of 50 m, 10 m apart, joined by
# semicircles of 5 m, started on the first leg; the mission preset
# otherwise (path model, current estimation, anti-windup).
scenario:
  preset: mission
  waypoints: [[0, 0], [50, 0], [50, 10], [0, 10], [0, 20], [50, 20], [50, 30], [0, 30]]
  turn-radius: 5
  U: 0.5
  rmax-deg: 20
  d0: 0
  beta0: 0
  duration: 900     # s: the mission ends when the last leg's end is passed
  Kd: 1
  Kbeta: 0.001
  Kdint: 0.01

stage1:
  Tp: [5, 10, 15]
  Nsteps: [10, 20]
  scenarios: &missions
    - {current-x: 0.1414, current-y: 0.1414}                         # 0.2 m/s at 45 deg
    # The zone must be wider than the fixes' noise, or no leg ever settles.
    - {current-x: 0.1414, current-y: 0.1414, navigation: gps, seed: 7, epsilon: 0.3}
    - {current-x: 0.1414, current-y: 0.1414, vehicle: dynamic}
    - {current-x: 0, current-y: 0.3}                                 # 0.3 m/s across the legs
    - {current-x: 0, current-y: 0, navigation: gps, seed: 7, epsilon: 0.3}  # still water, GPS

stage2:
  Kd: [0.5, 1, 2]
  Kbeta: [0.1, 0.3, 1]
  Kdint: [0.01, 0.1]
  scenarios: *missions

# A survey is judged by how tightly and how smoothly it holds its lines:
# the largest error once in the zone (H2) counts twice, the areas, the
# settling time and the yaw-rate activity once; the approach angles and the
# U-turn's overshoots (chi, H_par, H_perp) describe the paper's start, not a
# survey leg, and count nothing.
weights: {H2: 2, A1: 1, A2: 1, A3_star: 1, t_s: 1, dr_mean: 1, chi_mean: 0, chi_max: 0, H_par: 0, H_perp: 0}

limits:
  max_abs_d: 20           # m: further from the path than this = diverged
  max_solver_failures: 0  # any failed solve disqualifies a run
