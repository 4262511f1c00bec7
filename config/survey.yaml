# The survey benchmark (docs/survey.md): every scheme on a lawnmower of
# 4 legs of 50 m, 10 m apart, joined by semicircles of 5 m, starting on the
# first leg; 10 currents x 2 navigations x 2 vehicles = 40 scenarios.
# `base` takes the keys of `mpcg simulate --config`; each axis maps a label to
# the keys it sets. Each scheme runs with its scenario defaults otherwise.
description: >-
  Lawnmower of 4 legs of 50 m, 10 m apart, turn radius 5 m, U 0.5 m/s,
  |r| <= 20 deg/s, from d0 0, beta0 0 on the first leg; currents 0 to 0.3 m/s
  at 0, 45 and 90 degrees to the legs; ideal navigation and GPS (sigma 0.3 m,
  1 Hz); kinematic and dynamic vehicle.
schemes: [mpc, ilos, los, lcf]
base:
  waypoints: [[0, 0], [50, 0], [50, 10], [0, 10], [0, 20], [50, 20], [50, 30], [0, 30]]
  turn-radius: 5
  U: 0.5
  rmax-deg: 20
  d0: 0
  beta0: 0
  duration: 1200   # the slowest leg (0.3 m/s against) takes 225 s; the run stops at the end
axes:
  vehicle:
    kinematic: {vehicle: kinematic}
    dynamic: {vehicle: dynamic}
  navigation:
    ideal: {navigation: ideal}
    gps: {navigation: gps, seed: 7}   # sigma 0.3 m at 1 Hz (docs/navigation.md)
  current:   # label: speed [m/s] - angle to the legs [deg]
    c0: {current-x: 0, current-y: 0}
    c0.1-0: {current-x: 0.1, current-y: 0}
    c0.1-45: {current-x: 0.070710678118654752, current-y: 0.070710678118654752}
    c0.1-90: {current-x: 0, current-y: 0.1}
    c0.2-0: {current-x: 0.2, current-y: 0}
    c0.2-45: {current-x: 0.14142135623730950, current-y: 0.14142135623730950}
    c0.2-90: {current-x: 0, current-y: 0.2}
    c0.3-0: {current-x: 0.3, current-y: 0}
    c0.3-45: {current-x: 0.21213203435596426, current-y: 0.21213203435596426}
    c0.3-90: {current-x: 0, current-y: 0.3}
