# mpcg as a multi-process simulation: one container per process, all on the
# host network (DDS on 127.0.0.1, unicast, UDP only), in lock-step
# (simulated time), so the 4-leg lawnmower runs as fast as the solver allows
# and repeats exactly. The recorder writes log.csv and summary.json to
# ${MPCG_OUT:-./out} (relative to this directory) and exits when the mission
# is complete; with --abort-on-container-exit the others are then stopped.
#
#   docker build -t mpcg -f docker/Dockerfile .
#   docker compose -f docker/compose.yaml up --abort-on-container-exit --exit-code-from recorder
#   docker compose -f docker/compose.yaml -f docker/compose.fastdds.yaml up ...   # all Fast DDS
#   docker compose -f docker/compose.yaml -f docker/compose.mixed.yaml up ...     # mixed vendors
#
# This file alone is all-Cyclone DDS (or all of $MPCG_DDS_VENDOR).
# Environment: MPCG_IMAGE (mpcg:latest), MPCG_DDS_DOMAIN (0), MPCG_DDS_NETWORK
# (loopback; "default" reads /etc/mpcg/cyclonedds.xml and fastdds.xml, copies
# of the files next to this one), MPCG_VEHICLE (asv-1), MPCG_OUT (./out),
# MPCG_RECORD_TIMEOUT (600 s of wall time).
#
# The Fast DDS shared-memory trap: containers that share the network but not
# /dev/shm look like one host to Fast DDS, which then prefers shared memory,
# discovers its peers and delivers nothing. Both networks here are UDP only
# (loopback: built in code; default: docker/fastdds.xml has
# useBuiltinTransports=false), so no IPC namespace needs to be shared and
# `ipc: host` is deliberately not used.

x-mpcg: &mpcg
  image: ${MPCG_IMAGE:-mpcg:latest}
  network_mode: host
  stop_grace_period: 5s
  environment: &mpcg-env
    MPCG_DDS_VENDOR: ${MPCG_DDS_VENDOR:-cyclone}
    MPCG_DDS_DOMAIN: ${MPCG_DDS_DOMAIN:-0}
    MPCG_DDS_NETWORK: ${MPCG_DDS_NETWORK:-loopback}

services:
  mission:
    <<: *mpcg
    command: ["mpcg", "mission", "--lockstep", "--config", "/etc/mpcg/scenario.yaml",
              "--vehicle", "${MPCG_VEHICLE:-asv-1}"]

  guidance_server:
    <<: *mpcg
    command: ["guidance_server", "--lockstep"]

  low_level_controller:
    <<: *mpcg
    command: ["low_level_controller", "--lockstep", "--config", "/etc/mpcg/scenario.yaml"]

  recorder:
    <<: *mpcg
    command: ["mpcg", "record", "--lockstep", "--config", "/etc/mpcg/scenario.yaml",
              "--vehicle", "${MPCG_VEHICLE:-asv-1}", "--out", "/out", "--until-complete",
              "--duration", "1e9", "--timeout", "${MPCG_RECORD_TIMEOUT:-600}"]
    volumes:
      - ${MPCG_OUT:-./out}:/out

  # Waits for its three NavState readers (guidance_server, low_level_controller,
  # recorder) before the first step, so the start order does not matter.
  vehicle_sim:
    <<: *mpcg
    command: ["vehicle_sim", "--lockstep", "--config", "/etc/mpcg/scenario.yaml",
              "--vehicle", "${MPCG_VEHICLE:-asv-1}", "--wait-readers", "3"]
