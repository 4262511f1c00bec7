stage1:
  Tp: [5, 5]
  Nsteps: [1]
