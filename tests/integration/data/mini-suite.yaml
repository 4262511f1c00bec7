# A 2-scenario suite for test_cli_survey: the survey's lawnmower cut to 2 legs
# of 20 m, kinematic vehicle, ideal navigation, two currents.
description: mini survey for the CLI test
base:
  waypoints: [[0, 0], [20, 0], [20, 10], [0, 10]]
  turn-radius: 5
  U: 0.5
  rmax-deg: 20
  d0: 0
  beta0: 0
  duration: 200
axes:
  current:
    c0: {current-x: 0, current-y: 0}
    c0.2-45: {current-x: 0.14142135623730950, current-y: 0.14142135623730950}
