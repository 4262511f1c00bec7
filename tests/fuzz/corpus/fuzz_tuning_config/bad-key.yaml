stage1:
  NSteps: [1]
