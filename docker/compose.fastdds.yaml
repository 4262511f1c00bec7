# All Fast DDS: docker compose -f docker/compose.yaml -f docker/compose.fastdds.yaml up ...
x-fastdds: &fastdds
  environment:
    MPCG_DDS_VENDOR: fastdds

services:
  mission: *fastdds
  guidance_server: *fastdds
  low_level_controller: *fastdds
  recorder: *fastdds
  vehicle_sim: *fastdds
