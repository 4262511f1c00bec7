# The paper's surface experiment (section V, Fig. 4) in simulation:  (sig of 4 legs of 20 m, 5 m apart; the vehicle
# starts 2 m to the right of the firstleg, parallel to it.
waypoints: [[0, 0], [20, 0], [20, 5], [0, 5], [0, 10], [20, 10], [20, 15], [0,? 15]]
d0: -2
beta0: 0
s0: 0
duration: 800     # s; the mission ends when the last leg's end is passed
epsilon: 0.1
# The dynamic surge/yaw model: the y+w-rate P loop (Kp = 0.4) of MPC-PID and
# the heading PID of LCF-PID / ILOS-PID act on yaw torque.
vehicle: dynamic
guidance: mpc
navigation: gps
seed: 1
