# The scenario every service reads (--config): mpcg simulate's defaults on the
# 4-leg lawnmower (the waypoints `mpcg launch` writes). Mount another one on
# /etc/mpcg/scenario.yaml to change it.
# duration is 1200 s, not simulate's 400: the mission completes at about
# 262 s, and vehicle_sim exits when it reaches the duration; a long one keeps
# it running until the recorder has finished, so that the first container to
# exit (--abort-on-container-exit) is the recorder.
duration: 1200
waypoints: [[0, 0], [20, 0], [20, 5], [0, 5], [0, 10], [20, 10], [20, 15], [0, 15]]
turn-radius: 2.5  # semicircles between the survey legs, as mpcg launch flies them
