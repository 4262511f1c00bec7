# All Cyclone DDS, whatever $MPCG_DDS_VENDOR says:
#   docker compose -f docker/compose.yaml -f docker/compose.cyclone.yaml up ...
x-cyclone: &cyclone
  environment:
    MPCG_DDS_VENDOR: cyclone

services:
  mission: *cyclone
  guidance_server: *cyclone
  low_level_controller: *cyclone
  recorder: *cyclone
  vehicle_sim: *cyclone
