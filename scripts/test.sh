#!/usr/bin/env bash
# Builds everything and runs the whole test suite; the last lines are
# "tests that needed a retry: ..." and the suite's summary in ctest's words
# ("100% tests passed, 0 tests failed out of N").
#
# The suite includes the bounded fuzzing run (label fuzz: scripts/fuzz.sh,
# its own clang build, 60 s a target, about 15 minutes) and, as root (CI, a
# fresh Debian 12 machine), the container test (label docker: Podman,
# debootstrap and docker-compose, installed by the test itself; about 10
# minutes). MPCG_SLOW_TESTS=OFF leaves both out, MPCG_DOCKER_TESTS=OFF or
# MPCG_FUZZ_TESTS=OFF one of them.
set -euo pipefail
cd "$(dirname "$0")/.."
slow=${MPCG_SLOW_TESTS:-ON}
docker_tests=${MPCG_DOCKER_TESTS:-$slow}
fuzz_tests=${MPCG_FUZZ_TESTS:-$slow}
if [[ $(id -u) -ne 0 ]]; then
  docker_tests=OFF  # podman, debootstrap: root only
fi
MPCG_CMAKE_ARGS="-DMPCG_DOCKER_TESTS=$docker_tests -DMPCG_FUZZ_TESTS=$fuzz_tests" ./scripts/build.sh
cd build

# The whole suite runs once, with no retry. Each test that failed then runs
# once more (ctest --rerun-failed), and the command fails if any fails again.
# Why a second run at all: a few system tests hold wall-clock bounds of a
# real-time loop (the Fast DDS capacity flood: at most 2 answers missed in a
# row; an ownership handover within 2 samples; a standby's 1-sample gap),
# and a machine loaded far beyond its cores can miss them without a fault
# in the product. The secure cross-vendor stall is not a reason: the
# processes recover from it (docs/security.md).
# Every test that needed the second run is named in the last lines, so a
# retry never goes unseen (docs/reliability.md, section 1).
failed_list=Testing/Temporary/LastTestsFailed.log
first_output=$(mktemp)
trap 'rm -f "$first_output"' EXIT
rm -f "$failed_list"  # ctest leaves it from a former run when all pass
status=0
ctest --output-on-failure --timeout 900 "$@" 2>&1 | tee "$first_output" || status=$?
summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+$' "$first_output" |
  tail -n 1 || true)
if [[ $status -eq 0 ]]; then
  echo "tests that needed a retry: none"
  [[ -z $summary ]] || echo "$summary"  # ctest's own line, last again
  exit 0
fi
if [[ ! -s $failed_list || -z $summary ]]; then
  exit "$status"  # ctest itself failed (no test ran): nothing to retry
fi

join_names() { cut -d: -f2- "$1" | paste -sd, - | sed 's/,/, /g'; }
retried=$(join_names "$failed_list")
echo "rerunning once each test that failed: $retried"
rerun_status=0
ctest --output-on-failure --timeout 900 "$@" --rerun-failed || rerun_status=$?
total=$(sed -E 's/.* out of ([0-9]+)$/\1/' <<<"$summary")
echo "tests that needed a retry: $retried"
if [[ $rerun_status -eq 0 ]]; then
  echo "100% tests passed, 0 tests failed out of $total"
  exit 0
fi
echo "tests that failed twice in a row: $(join_names "$failed_list")"
failed=$(wc -l <"$failed_list")
percent=$((((total - failed) * 200 + total) / (2 * total)))  # rounded, as ctest does
((percent < 100)) || percent=99
echo "$percent% tests passed, $failed tests failed out of $total"
exit "$rerun_status"
