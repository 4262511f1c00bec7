no_dint: yes
nu-hat: 0.1
tol: 1e-8
max-iter: 50
max-solve-time: 1
rk4-substeps: 2
s0: 3
beta0: 0.5
