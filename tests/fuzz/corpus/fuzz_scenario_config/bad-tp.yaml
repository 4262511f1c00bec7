Tp: -1
