Nsteps: 2.5
