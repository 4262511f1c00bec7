# Mixed vendors: every hop of the loop crosses from one vendor to the other.
#   mission (Cyclone) -> guidance_server (Fast DDS) -> low_level_controller
#   (Cyclone) -> vehicle_sim (Fast DDS) -> back; the recorder (Cyclone) hears
#   all of them.
#   docker compose -f docker/compose.yaml -f docker/compose.mixed.yaml up ...
services:
  mission:
    environment:
      MPCG_DDS_VENDOR: cyclone
  guidance_server:
    environment:
      MPCG_DDS_VENDOR: fastdds
  low_level_controller:
    environment:
      MPCG_DDS_VENDOR: cyclone
  vehicle_sim:
    environment:
      MPCG_DDS_VENDOR: fastdds
  recorder:
    environment:
      MPCG_DDS_VENDOR: cyclone
