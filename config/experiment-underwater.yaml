# The paper's underwater experiment (section V, Fig. 5) in simulation: e-URoPe
# at 1.4 m depth with USBL fixes (sigma 0.1 m, one per 2 s, 2 % outliers of 3-10 m),
# docs/scenarios.md. The same as the built-in name 'underwater':
#   build/bin/mpcg compare config/experiment-underwater.yaml --out runs/compare-underwater
# 'guidance' is overridden per scheme by mpcg compare (mpc, lcf, ilos).

preset: paper     # the paper's OCP; the keys below are section V's changes to it
# MPC: no d_int, Kbeta = 0.1 (Kd = 1), section IV's Tp = 30 s, Nsteps = 10.
Tp: 30
Nsteps: 10
horizon-mode: acado
model: linear
Kd: 1
Kbeta: 0.1
no-dint: true
U: 0.2            # m/s through the water
rmax-deg: 12      # |r| <= 12 deg/s
current-x: 0      # negligible current
current-y: 0
Ts: 0.125
# The mission (ours): a lawnmower of 4 legs of 20 m, 5 m apart; the vehicle
# starts 2 m to the right of the first leg, parallel to it.
waypoints: [[0, 0], [20, 0], [20, 5], [0, 5], [0, 10], [20, 10], [20, 15], [0, 15]]
d0: -2
beta0: 0
s0: 0
duration: 800     # s; the mission ends when the last leg's end is passed
epsilon: 0.1
# The dynamic surge/yaw model: the yaw-rate P loop (Kp = 0.4) of MPC-PID and
# the heading PID of LCF-PID / ILOS-PID act on yaw torque.
vehicle: dynamic
guidance: mpc
navigation: usbl
seed: 1
