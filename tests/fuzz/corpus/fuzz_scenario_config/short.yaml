Tp: 10
Nsteps: 5
d0: 5
duration: 30
