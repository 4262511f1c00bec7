# The paper's two-stage tuning (section IV.B-C; docs/scenarios.md).
#   build/bin/mpcg tune config/paper-tuning.yaml --out runs/paper-tuning
# Stage 1: 6 x 5 candidates x 2 initial conditions = 60 runs; stage 2: 125
# runs at the stage-1 pick. Format and scoring: docs/tuning.md.

# The base scenario, in the keys of `mpcg simulate --config` (these are the
# defaults, written out so the file says what was tuned).
scenario:
  preset: paper     # the paper's OCP: straight-line model, no estimation, no anti-windup
  U: 0.5            # m/s through the water
  current-x: 0.2    # m/s, across the line (the line runs along the earth y axis)
  current-y: 0.0
  rmax-deg: 20      # |r| <= 20 deg/s
  Ts: 0.125
  duration: 120     # s per run (ours: the paper does not say)
  epsilon: 0.1
  model: linear
  horizon-mode: acado   # Nsteps control intervals of Tp/Nsteps (ACADO's OCP(0, Tp, Nsteps))
  Tp: 30            # the horizon of stage 2 when it is run alone
  Nsteps: 10
  Kd: 1             # stage-1 weights
  Kbeta: 0.001
  Kdint: 0.01
  d0: 0
  beta0: 3.141592653589793

stage1:
  Tp: [1, 5, 10, 20, 30, 60]
  Nsteps: [1, 5, 10, 15, 20]
  # The pick must stabilise both (the paper's Table I is the d0 = 0 one).
  initial_conditions:
    - {d0: 0, beta0: 3.141592653589793}
    - {d0: 5, beta0: 3.141592653589793}

stage2:
  Kd: [0.01, 0.1, 1, 2, 5]
  Kbeta: [0.001, 0.01, 0.1, 2, 5]
  Kdint: [0.001, 0.01, 0.1, 1, 2]
  # Table II is from d0 = 0, beta0 = pi only.
  initial_conditions:
    - {d0: 0, beta0: 3.141592653589793}

# All ten indices weigh 1, as in the paper; e.g. {H2: 2} would double one.
weights: {}

limits:
  max_abs_d: 100          # m: further from the line than this = diverged
  max_solver_failures: 0  # any failed solve disqualifies a run
