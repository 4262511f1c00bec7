add_subdirectory(path)      # lines, lawnmower, leg switching
add_subdirectory(mpc)       # the MPC: Radau collocation transcribed for Ipopt
add_subdirectory(guidance)  # guidance laws turning navigation into yaw-rate references
