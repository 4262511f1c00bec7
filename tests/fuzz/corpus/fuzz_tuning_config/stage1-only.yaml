stage1:
  Tp: [5, 10]
  Nsteps: [2, 4]
