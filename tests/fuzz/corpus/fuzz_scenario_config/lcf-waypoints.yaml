guidance: lcf
waypoints: "0,0;50,0;50,10"
switch_distance: 2
lcf-approach-angle-deg: 30
