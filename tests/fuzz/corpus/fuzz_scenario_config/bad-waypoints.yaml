waypoints: [[0, 0], [0, 0]]
