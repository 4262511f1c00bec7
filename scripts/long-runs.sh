#!/usr/bin/env bash
# Long runs. Two runs of the whole DDS system through
# `mpcg launch` (mission, guidance_server, low_level_controller, vehicle_sim,
# recorder: five processes on Cyclone DDS, loopback):
#
# 1. Lock-step, a long lawnmower, SIM_SECONDS of simulated time (default one
#    hour), built with -fsanitize=address,undefined (gcc,
#    -fno-sanitize-recover=undefined) in build-asan, ASAN_OPTIONS
#    detect_leaks=1:halt_on_error=1. Every sanitizer report goes to a file in
#    OUT/sanitizers/; the script fails if there is any, or if a process log
#    has one.
# 2. Real time, RT_SECONDS of wall clock (default 10 minutes), Release build:
#    fails on any deadline miss (the Status counters of every process, as
#    the recorder's summary.json lists them) or if a process's resident
#    memory (VmRSS) grows more than RSS_GROWTH_KB between 20 % of the run
#    (minute 2 of 10) and its end. RSS is sampled every RSS_PERIOD s. The
#    recorder is shown but not judged: it holds the whole run in memory.
#
# Usage: scripts/long-runs.sh [--quick] [--sim-seconds S] [--rt-seconds S]
#            [--no-asan] [--skip-lockstep] [--skip-realtime] [--bin-dir DIR] [--out DIR]
#   --quick       300 simulated s and 60 real s (what ctest -L long runs)
#   --no-asan     run the lock-step part on the Release binaries (no sanitizer build)
#   --bin-dir     use these Release binaries instead of building build/
# Environment: MPCG_LONG_SIM_SECONDS, MPCG_LONG_RT_SECONDS, MPCG_LONG_RSS_PERIOD,
#   MPCG_LONG_RSS_GROWTH_KB (default 768), MPCG_LONG_DOMAIN (default 220; the
#   real-time run uses it + 1), MPCG_LONG_OUT (default out/long-runs), MPCG_JOBS.
# Prints the figures and writes OUT/long-runs.json.
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
SIM_SECONDS="${MPCG_LONG_SIM_SECONDS:-3600}"
RT_SECONDS="${MPCG_LONG_RT_SECONDS:-600}"
RSS_PERIOD="${MPCG_LONG_RSS_PERIOD:-10}"
# 768 kB: Cyclone's two receive buffers per process (256 KiB each, filled and
# replaced in turn: services/dds/src/vendor.cpp) plus 256 kB of allocator slack.
RSS_GROWTH_KB="${MPCG_LONG_RSS_GROWTH_KB:-768}"
DOMAIN="${MPCG_LONG_DOMAIN:-220}"
OUT="${MPCG_LONG_OUT:-$ROOT/out/long-runs}"
JOBS="${MPCG_JOBS:-2}"
ASAN=1
LOCKSTEP=1
REALTIME=1
BIN_DIR=""

while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) SIM_SECONDS=300; RT_SECONDS=60; RSS_PERIOD=5 ;;
    --sim-seconds) SIM_SECONDS="$2"; shift ;;
    --rt-seconds) RT_SECONDS="$2"; shift ;;
    --no-asan) ASAN=0 ;;
    --skip-lockstep) LOCKSTEP=0 ;;
    --skip-realtime) REALTIME=0 ;;
    --bin-dir) BIN_DIR="$2"; shift ;;
    --out) OUT="$2"; shift ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "long-runs.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
for value in "$SIM_SECONDS" "$RT_SECONDS" "$RSS_PERIOD" "$RSS_GROWTH_KB" "$DOMAIN"; do
  [[ "$value" =~ ^[0-9]+$ ]] || { echo "long-runs.sh: '$value' is not a whole number" >&2; exit 2; }
done

SCRIPT_START=$(date +%s)
mkdir -p "$OUT"
FAILED=0
fail() { echo "long-runs: FAIL: $*" >&2; FAILED=1; }

build_release() {
  if [[ -n "$BIN_DIR" ]]; then return; fi
  cmake -S "$ROOT" -B "$ROOT/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  nice cmake --build "$ROOT/build" -j"$JOBS" --target mpcg guidance_server low_level_controller vehicle_sim
  BIN_DIR="$ROOT/build/bin"
}

# Sanitized binaries: -O1 -g (no NDEBUG, so asserts are on), frame pointers
# for stacks, no tests or benchmarks (only the four executables are built).
build_asan() {
  local flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$ROOT" -B "$ROOT/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DMPCG_BUILD_TESTS=OFF -DMPCG_BUILD_BENCHMARKS=OFF >/dev/null
  nice cmake --build "$ROOT/build-asan" -j"$JOBS" --target mpcg guidance_server low_level_controller vehicle_sim
}

# A lawnmower of LEGS legs of LENGTH m, 5 m apart, from the origin along +x,
# as a scenario YAML (mpcg simulate's other defaults: start pointing back
# along the first leg, 0.2 m/s current, U = 0.5 m/s, |r| <= 20 deg/s).
write_scenario() {
  local file="$1" legs="$2" length="$3" duration="$4"
  {
    echo "# scripts/long-runs.sh: $legs legs of $length m, 5 m apart"
    echo "duration: $duration"
    printf "waypoints: ["
    local i x0 x1 y
    for ((i = 0; i < legs; i++)); do
      y=$((5 * i))
      if ((i % 2 == 0)); then x0=0; x1=$length; else x0=$length; x1=0; fi
      ((i > 0)) && printf ", "
      printf "[%s, %s], [%s, %s]" "$x0" "$y" "$x1" "$y"
    done
    echo "]"
  } >"$file"
}

# Legs enough for `seconds` at 0.5 m/s (each leg and its 5 m cross segment),
# plus one, so the mission is still going when the recording stops.
legs_for() {
  local seconds="$1" length="$2"
  echo $((seconds / ((length + 5) * 2) + 2))
}

json_field() {  # json_field FILE EXPRESSION (Python, on `s`)
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print($2)" "$1"
}

# ---------------------------------------------------------------- part 1
run_lockstep() {
  local bin="$1" dir="$OUT/lockstep"
  rm -rf "$dir"; mkdir -p "$dir/sanitizers"
  local legs; legs=$(legs_for "$SIM_SECONDS" 100)
  write_scenario "$dir/scenario.yaml" "$legs" 100 $((SIM_SECONDS + 600))
  echo "long-runs: lock-step, $SIM_SECONDS simulated s ($legs legs of 100 m), $bin"
  local start; start=$(date +%s)
  local status=0
  ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:log_path=$dir/sanitizers/asan" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$dir/sanitizers/ubsan" \
    "$bin/mpcg" launch --lockstep --domain "$DOMAIN" --config "$dir/scenario.yaml" \
      --out "$dir" --duration "$SIM_SECONDS" --timeout $((SIM_SECONDS * 2 + 600)) \
      >"$dir/launch.log" 2>&1 || status=$?
  LOCKSTEP_WALL=$(( $(date +%s) - start ))
  cat "$dir/launch.log"
  [[ $status -eq 0 ]] || fail "lock-step launch exited with $status (see $dir)"
  local reports
  reports=$(find "$dir/sanitizers" -type f -size +0 | wc -l)
  if grep -lE "ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: .*Sanitizer" "$dir"/*.log >/dev/null 2>&1; then
    reports=$((reports + 1))
  fi
  SANITIZER_REPORTS=$reports
  if ((reports > 0)); then
    fail "$reports sanitizer report(s): $(find "$dir/sanitizers" -type f -size +0 | tr '\n' ' ')"
    find "$dir/sanitizers" -type f -size +0 -exec head -40 {} \;
  fi
  if [[ -f "$dir/summary.json" ]]; then
    LOCKSTEP_ROWS=$(($(wc -l <"$dir/log.csv") - 1))
    LOCKSTEP_SIM=$(tail -1 "$dir/log.csv" | cut -d, -f1)
    LOCKSTEP_MAXR=$(json_field "$dir/summary.json" "round(s['max_abs_r_ref_deg'], 4)")
    LOCKSTEP_LEGS=$(json_field "$dir/summary.json" "len(s['legs'])")
    LOCKSTEP_FAIL=$(json_field "$dir/summary.json" "s['solver']['failures']")
    if /usr/bin/python3 -c "import sys; sys.exit(0 if float('$LOCKSTEP_SIM') >= $SIM_SECONDS - 1 else 1)"; then :; else
      fail "lock-step run recorded only $LOCKSTEP_SIM of $SIM_SECONDS simulated s"
    fi
    if /usr/bin/python3 -c "import sys; sys.exit(0 if $LOCKSTEP_MAXR <= 20.0 + 1e-9 else 1)"; then :; else
      fail "lock-step max |r_ref| $LOCKSTEP_MAXR deg/s above 20"
    fi
  else
    fail "lock-step run wrote no summary.json"
  fi
  echo "long-runs: lock-step: ${LOCKSTEP_SIM:-?} simulated s ($LOCKSTEP_ROWS samples, ${LOCKSTEP_LEGS:-?} lines) in $LOCKSTEP_WALL s wall, sanitizer reports $SANITIZER_REPORTS, max |r_ref| ${LOCKSTEP_MAXR:-?} deg/s, solver failures ${LOCKSTEP_FAIL:-?}"
}

# ---------------------------------------------------------------- part 2
# RSS of every child of the launcher, every RSS_PERIOD s: "t pid name kB".
sample_rss() {
  local launcher="$1" file="$2" start="$3"
  while kill -0 "$launcher" 2>/dev/null; do
    local now=$(( $(date +%s) - start ))
    local pid
    for pid in $(ps -o pid= --ppid "$launcher" 2>/dev/null); do
      local name rss
      name=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | awk '{n=$1; sub(".*/", "", n); if (n == "mpcg") n = n "-" $2; print n}')
      rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
      [[ -n "$name" && -n "$rss" ]] && echo "$now $pid $name $rss" >>"$file"
    done
    sleep "$RSS_PERIOD"
  done
}

run_realtime() {
  local bin="$1" dir="$OUT/realtime"
  rm -rf "$dir"; mkdir -p "$dir"
  local legs; legs=$(legs_for "$RT_SECONDS" 50)
  write_scenario "$dir/scenario.yaml" "$legs" 50 $((RT_SECONDS + 60))
  echo "long-runs: real time, $RT_SECONDS s ($legs legs of 50 m), $bin, RSS every $RSS_PERIOD s"
  local start; start=$(date +%s)
  "$bin/mpcg" launch --domain $((DOMAIN + 1)) --config "$dir/scenario.yaml" --out "$dir" \
    --duration "$RT_SECONDS" --timeout $((RT_SECONDS + 300)) >"$dir/launch.log" 2>&1 &
  local launcher=$!
  sleep 1
  sample_rss "$launcher" "$dir/rss.txt" "$start" &
  local sampler=$!
  local status=0
  wait "$launcher" || status=$?
  wait "$sampler" || true
  REALTIME_WALL=$(( $(date +%s) - start ))
  cat "$dir/launch.log"
  [[ $status -eq 0 ]] || fail "real-time launch exited with $status (see $dir)"
  if [[ ! -f "$dir/summary.json" ]]; then fail "real-time run wrote no summary.json"; return; fi
  DEADLINE_MISSES=$(json_field "$dir/summary.json" "s.get('deadline_misses_total', -1)")
  echo "long-runs: real time: deadline misses per process:"
  json_field "$dir/summary.json" "'\n'.join('  %-22s %-6s deadline misses %d, rejected %d, solver failures %d, published %d' % (p['process'], p['vehicle_id'] or '-', p['deadline_misses'], p['rejected_messages'], p['solver_failures'], p['published']) for p in s['processes'])"
  local processes; processes=$(json_field "$dir/summary.json" "len(set(p['process'] for p in s['processes']))")
  ((processes >= 3)) || fail "Status heard from only $processes processes"
  [[ "$DEADLINE_MISSES" == "0" ]] || fail "$DEADLINE_MISSES deadline misses in the real-time run"
  REALTIME_MAXR=$(json_field "$dir/summary.json" "round(s['max_abs_r_ref_deg'], 4)")
  # Memory: start (first sample), at 20 % of the run, end (last), max.
  RSS_REPORT=$(/usr/bin/python3 - "$dir/rss.txt" "$RT_SECONDS" "$RSS_GROWTH_KB" <<'PY'
import sys, collections
path, seconds, limit = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
series = collections.defaultdict(list)
for line in open(path):
    t, pid, name, kb = line.split()
    series[name].append((float(t), int(kb)))
bad = 0
for name, points in sorted(series.items()):
    points.sort()
    kb = [p[1] for p in points]
    mark = [p for p in points if p[0] >= 0.2 * seconds]
    ref = mark[0][1] if mark else kb[0]
    growth = kb[-1] - ref
    # The recorder keeps every sample of the run (about 1 kB each) to write
    # log.csv at the end: it grows by design, so it is shown, not judged.
    if name == "mpcg-record":
        flag = "(holds the run)"
    else:
        flag = "OK" if growth <= limit else "GROWS"
        bad += flag != "OK"
    print("  %-22s start %7d kB  at %3.0f s %7d kB  end %7d kB  max %7d kB  growth %+6d kB  %s"
          % (name, kb[0], mark[0][0] if mark else 0, ref, kb[-1], max(kb), growth, flag))
print("BAD %d" % bad)
PY
)
  echo "long-runs: real time: resident memory (limit +$RSS_GROWTH_KB kB from 20 % of the run to the end):"
  echo "$RSS_REPORT" | grep -v '^BAD'
  local bad; bad=$(echo "$RSS_REPORT" | awk '/^BAD/ {print $2}')
  [[ "$bad" == "0" ]] || fail "$bad process(es) grew more than $RSS_GROWTH_KB kB"
  echo "long-runs: real time: $RT_SECONDS s in $REALTIME_WALL s wall, deadline misses $DEADLINE_MISSES, max |r_ref| $REALTIME_MAXR deg/s"
}

# ---------------------------------------------------------------- main
if ((LOCKSTEP)); then
  if ((ASAN)); then
    asan_start=$(date +%s)
    build_asan
    ASAN_BUILD_WALL=$(( $(date +%s) - asan_start ))
    echo "long-runs: sanitizer build took $ASAN_BUILD_WALL s"
    run_lockstep "$ROOT/build-asan/bin"
  else
    build_release
    run_lockstep "$BIN_DIR"
  fi
fi
if ((REALTIME)); then
  build_release
  run_realtime "$BIN_DIR"
fi

TOTAL=$(( $(date +%s) - SCRIPT_START ))
/usr/bin/python3 - "$OUT/long-runs.json" <<PY
import json, sys
json.dump({
  "sanitized": bool($ASAN) and bool($LOCKSTEP),
  "asan_build_s": ${ASAN_BUILD_WALL:-None},
  "lockstep": {"simulated_s": ${LOCKSTEP_SIM:-None}, "wall_s": ${LOCKSTEP_WALL:-None},
               "sanitizer_reports": ${SANITIZER_REPORTS:-None},
               "max_abs_r_ref_deg": ${LOCKSTEP_MAXR:-None}},
  "realtime": {"seconds": $RT_SECONDS if $REALTIME else None, "wall_s": ${REALTIME_WALL:-None},
               "deadline_misses": ${DEADLINE_MISSES:-None},
               "max_abs_r_ref_deg": ${REALTIME_MAXR:-None}},
  "total_s": $TOTAL, "failed": bool($FAILED)}, open(sys.argv[1], "w"), indent=2)
PY
echo "long-runs: total $TOTAL s; wrote $OUT/long-runs.json"
if ((FAILED)); then echo "long-runs: FAILED" >&2; exit 1; fi
echo "long-runs: OK"
