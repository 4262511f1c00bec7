#!/usr/bin/env bash
# The docker/ set-up for real, on a machine without a Docker engine or a
# reachable registry (docs/containers.md): Podman serves the Docker
# API, a debootstrapped Debian 12 is the base image, docker-compose runs the
# mixed-vendor composition on the host network in lock-step, and the
# recorder's summary.json is checked. As root. Cleans up every container,
# image, the Podman service and its temporary files on exit.
#
#   tests/docker/run-compose-test.sh            # from anywhere
#
# Environment: MPCG_DOCKER_TEST_TIMEOUT (s for the composition, 600),
# MPCG_DOCKER_TEST_DOMAIN (DDS domain, 230), MPCG_DOCKER_JOBS (2),
# MPCG_DOCKER_KEEP_IMAGES=1 (keep the images, for debugging; default removes).
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$PWD
started=$(date +%s)
compose_timeout=${MPCG_DOCKER_TEST_TIMEOUT:-600}
domain=${MPCG_DOCKER_TEST_DOMAIN:-230}
jobs=${MPCG_DOCKER_JOBS:-2}
base_image=localhost/debian:bookworm
image=mpcg:test
project=mpcgtest$$

log() { printf 'run-compose-test: %s\n' "$*" >&2; }
fail() { log "FAIL: $*"; exit 1; }

[[ $(id -u) -eq 0 ]] || fail "must run as root (podman, debootstrap)"

# 1. Packages, only if missing.
missing=()
for package in podman runc debootstrap docker-compose; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done
if ((${#missing[@]})); then
  log "installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}" >&2
fi

tmp=$(mktemp -d /tmp/mpcg-docker-test.XXXXXX)
service_pid=""
images_before=""
containers_before=""
compose=(docker-compose -p "$project" -f docker/compose.yaml -f docker/compose.mixed.yaml)

cleanup() {
  local status=$?
  set +e
  trap - EXIT
  if [[ -n $service_pid ]]; then
    log "cleaning up"
    timeout 60 "${compose[@]}" down --remove-orphans --timeout 5 >/dev/null 2>&1
  fi
  # Every container this run created (compose's, and any build left over).
  local id
  for id in $(podman ps -a -q --no-trunc 2>/dev/null); do
    grep -qx "$id" <<<"$containers_before" || podman rm -f "$id" >/dev/null 2>&1
  done
  if [[ -n $service_pid ]]; then
    kill "$service_pid" 2>/dev/null
    wait "$service_pid" 2>/dev/null
  fi
  if [[ ${MPCG_DOCKER_KEEP_IMAGES:-0} != 1 ]]; then
    podman rmi -f "$image" >/dev/null 2>&1
    # Every image this run created: the base, the build stage, dangling layers.
    for id in $(podman images -a -q --no-trunc 2>/dev/null); do
      grep -qx "$id" <<<"$images_before" || podman rmi -f "$id" >/dev/null 2>&1
    done
  fi
  rm -rf "$tmp"
  log "wall time $(($(date +%s) - started)) s"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# 2. A containers.conf that fits this sandbox.
cat >"$tmp/containers.conf" <<'CONF'
[containers]
default_ulimits = []
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
CONF
export CONTAINERS_CONF=$tmp/containers.conf
images_before=$(podman images -a -q --no-trunc)
containers_before=$(podman ps -a -q --no-trunc)

# 3. The base image: debootstrap from the machine's own mirror (never
# written into the repository), imported as localhost/debian:bookworm.
if [[ ${MPCG_DOCKER_KEEP_IMAGES:-0} == 1 ]] && podman image exists "$base_image"; then
  log "reusing $base_image"
else
  mirror=""
  if [[ -r /etc/apt/sources.list.d/debian.sources ]]; then
    mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)
  fi
  if [[ -z $mirror && -r /etc/apt/sources.list ]]; then
    mirror=$(awk '$1 == "deb" && $0 !~ /security/ {print $2; exit}' /etc/apt/sources.list)
  fi
  [[ -n $mirror ]] || fail "no Debian mirror in the apt configuration"
  log "debootstrap bookworm (minbase)"
  debootstrap --variant=minbase bookworm "$tmp/rootfs" "$mirror" >"$tmp/debootstrap.log" 2>&1 \
    || { tail -20 "$tmp/debootstrap.log" >&2; fail "debootstrap"; }
  rm -rf "$tmp"/rootfs/var/cache/apt/archives/*.deb "$tmp"/rootfs/var/lib/apt/lists/*
  tar -C "$tmp/rootfs" -c . | podman import - "$base_image" >"$tmp/import.log" 2>&1 \
    || { cat "$tmp/import.log" >&2; fail "podman import"; }
  rm -rf "$tmp/rootfs"
fi

# 4. The project's image.
log "podman build $image (make -j$jobs)"
podman build --network host --build-arg BASE_IMAGE="$base_image" --build-arg JOBS="$jobs" \
  --ignorefile docker/Dockerfile.dockerignore -t "$image" -f docker/Dockerfile . \
  >"$tmp/build.log" 2>&1 || { tail -40 "$tmp/build.log" >&2; fail "podman build"; }
built=$(date +%s)
log "image built in $((built - started)) s"
podman images --format '{{.Repository}}:{{.Tag}} {{.Size}}' \
  | grep -E "^(localhost/)?(mpcg:test|debian:bookworm) " >&2 || true

# 5. The Docker API on a socket of our own.
podman system service --time=0 "unix://$tmp/podman.sock" >"$tmp/service.log" 2>&1 &
service_pid=$!
for _ in $(seq 100); do [[ -S $tmp/podman.sock ]] && break; sleep 0.1; done
[[ -S $tmp/podman.sock ]] || fail "podman system service did not start"
export DOCKER_HOST=unix://$tmp/podman.sock

# 6-7. One run of the mixed-vendor composition until the recorder exits,
# then the checks: nobody left early, the mission finished, the bounds held.
#   compose_run NAME NETWORK    (NETWORK: loopback | default)
compose_run() {
  local name=$1 network=$2 out=$tmp/out-$1 began status first_exit
  mkdir -p "$out"
  export MPCG_IMAGE=$image MPCG_OUT=$out MPCG_DDS_DOMAIN=$domain MPCG_DDS_NETWORK=$network \
    MPCG_RECORD_TIMEOUT=$((compose_timeout - 30))
  log "[$name] docker-compose up (mixed vendors, network $network, domain $domain, limit ${compose_timeout} s)"
  began=$(date +%s)
  set +e
  timeout "$compose_timeout" "${compose[@]}" up --no-color --abort-on-container-exit \
    --exit-code-from recorder 2>&1 | tee "$tmp/compose-$name.log"
  status=${PIPESTATUS[0]}
  set -e
  log "[$name] composition ran $(($(date +%s) - began)) s, docker-compose exit status $status"
  timeout 60 "${compose[@]}" down --remove-orphans --timeout 5 >/dev/null 2>&1 || true

  ((status != 124)) || fail "[$name] the mission did not finish within ${compose_timeout} s"
  # An early exit: any service that ends before the recorder has the whole
  # mission, or with a non-zero status. (vehicle_sim may reach the end of its
  # configured duration, status 0, while the recorder writes its files.)
  early_exit=$(awk -v recorder="${project}_recorder_" '
    /recorder_1 *\| .*mission complete/ && !complete { complete = NR }
    /exited with code [0-9]+/ {
      if (index($0, recorder)) exit
      if (!complete || $NF != 0) { print; exit }
    }' "$tmp/compose-$name.log")
  [[ -z $early_exit ]] || fail "[$name] a service exited before the recorder finished: $early_exit"
  grep -qE "${project}_recorder_[0-9]+ exited with code 0" "$tmp/compose-$name.log" \
    || fail "[$name] the recorder did not exit with 0 (see the log above)"
  ((status == 0)) || fail "[$name] the recorder exited with $status"
  [[ -s $out/summary.json && -s $out/log.csv ]] || fail "[$name] no summary.json / log.csv"
  python3 - "$out/summary.json" <<'PY' || fail "[$name] summary.json does not meet the bounds"
import json, sys
s = json.load(open(sys.argv[1]))
legs = s.get("legs", [])
waypoints = s.get("scenario", {}).get("waypoints", [])
problems = []
if s.get("mission_complete") is not True:
    problems.append("mission not complete")
# One segment per line without arcs; with arcs (turn-radius > 0) also one per
# arc, less the lines the arcs use up (the lawnmower's cross legs).
with_arcs = s.get("scenario", {}).get("turn-radius", 0.0) > 0.0
if not legs or (len(legs) != len(waypoints) - 1 and not with_arcs) \
        or len(legs) < len(waypoints) - 1:
    problems.append(f"{len(legs)} legs for {len(waypoints)} waypoints")
if s.get("lines_completed") != len(legs):
    problems.append(f"lines_completed {s.get('lines_completed')} of {len(legs)}")
for leg in legs:
    if not leg.get("entered_zone"):
        problems.append(f"leg {leg.get('line')} never entered the convergence zone")
bound = s.get("scenario", {}).get("rmax-deg", 20.0)
r = s.get("max_abs_r_ref_deg")
if r is None or r > 20.0 + 1e-9 or r > bound + 1e-9:
    problems.append(f"max |r_ref| = {r} deg/s beyond {bound}")
print(f"summary: mission_complete={s.get('mission_complete')}, {len(legs)} legs, "
      f"lines_completed={s.get('lines_completed')}, max |r_ref| = {r} deg/s, "
      f"solver failures {s.get('solver', {}).get('failures')}, "
      f"settled legs {sum(1 for l in legs if l.get('settled'))}")
for problem in problems:
    print("  " + problem)
sys.exit(1 if problems else 0)
PY
  log "[$name] PASS"
}

# The processes' built-in loopback set-up, then the vendors' own XML files
# (docker/cyclonedds.xml, docker/fastdds.xml: UDP only, no shared memory).
compose_run loopback loopback
compose_run vendor-files default

log "PASS: the mixed-vendor composition completed the mission on both network set-ups (wall time $(($(date +%s) - started)) s)"
