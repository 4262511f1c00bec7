scenario: {duration: 20, Tp: 5}
stage2:
  Kd: [1]
  Kbeta: [0.1, 1]
  Kdint: [0]
  Tp: 10
  Nsteps: 5
  initial_conditions: [{d0: 1}]
weights: {H2: 2, t_s: 0}
limits: {max_abs_d: 50, max_solver_failures: 3}
