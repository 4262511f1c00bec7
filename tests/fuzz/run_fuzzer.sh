#!/usr/bin/env bash
# Runs one libFuzzer target on a copy of its seed corpus, so the repository's
# corpus is never modified, and prints one summary line:
#   <target>: <runs> runs in <s> s (<n>/s), cov <c>, ft <f>, corpus <seeds> seeds -> <units> units (<size>), crashes <k>
#
#   run_fuzzer.sh BINARY CORPUS_DIR SECONDS [DICT]   fuzz for SECONDS
#   run_fuzzer.sh --replay BINARY CORPUS_DIR         run every seed once
#
# Exit status non-zero on any crash, leak, timeout or invariant violation.
# Crashing inputs go to $MPCG_FUZZ_ARTIFACTS (default ./fuzz-artifacts/<target>/);
# $MPCG_FUZZ_RSS_MB (2048) and $MPCG_FUZZ_TIMEOUT (30 s per input) bound one input.
set -uo pipefail

if [[ ${1:-} == --replay ]]; then
  binary=$2 corpus=$3
  name=$(basename "$binary")
  files=("$corpus"/*)
  # Each seed once, no mutation: any crash reproduces here.
  "$binary" -rss_limit_mb="${MPCG_FUZZ_RSS_MB:-2048}" -timeout="${MPCG_FUZZ_TIMEOUT:-30}" \
    "${files[@]}" >/dev/null 2>"${TMPDIR:-/tmp}/$name.replay.log"
  status=$?
  if ((status != 0)); then
    tail -n 40 "${TMPDIR:-/tmp}/$name.replay.log" >&2
    echo "$name: replay of ${#files[@]} seeds FAILED (status $status)"
    exit 1
  fi
  echo "$name: replay of ${#files[@]} seeds ok"
  exit 0
fi

binary=$1 corpus=$2 seconds=${3:-60} dict=${4:-}
name=$(basename "$binary")
artifacts=${MPCG_FUZZ_ARTIFACTS:-$PWD/fuzz-artifacts/$name}
mkdir -p "$artifacts"
work=$(mktemp -d "${TMPDIR:-/tmp}/$name.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
cp "$corpus"/* "$work/corpus/" 2>/dev/null
seeds=$(find "$work/corpus" -type f | wc -l)

args=(-max_total_time="$seconds" -rss_limit_mb="${MPCG_FUZZ_RSS_MB:-2048}"
  -timeout="${MPCG_FUZZ_TIMEOUT:-30}" -max_len=4096 -print_final_stats=1
  -artifact_prefix="$artifacts/")
[[ -n $dict ]] && args+=(-dict="$dict")
# TMPDIR for the targets' scratch files, inside the temporary directory.
TMPDIR=$work "$binary" "${args[@]}" "$work/corpus" >"$work/log" 2>&1
status=$?
cp "$work/log" "$artifacts/last-run.log"

done_line=$(grep -E '^#[0-9]+' "$work/log" | tail -n 1)
runs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$work/log" || echo 0)
rate=$(grep -oP 'stat::average_exec_per_sec:\s*\K[0-9]+' "$work/log" || echo 0)
cov=$(grep -oP 'cov: \K[0-9]+' <<<"$done_line" || echo "?")
ft=$(grep -oP 'ft: \K[0-9]+' <<<"$done_line" || echo "?")
corp=$(grep -oP 'corp: \K[0-9]+/[0-9]+[a-zA-Z]*' <<<"$done_line" || echo "?")
crashes=$(find "$artifacts" -maxdepth 1 -newer "$work/corpus" \
  \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
echo "$name: $runs runs in $seconds s ($rate/s), cov $cov, ft $ft," \
  "corpus $seeds seeds -> ${corp%%/*} units (${corp#*/}), crashes $crashes"
if ((status != 0)); then
  grep -E 'ERROR|invariant|SUMMARY|Test unit written|==[0-9]+==' "$work/log" | head -n 20 >&2
  echo "$name: FAILED (status $status); log in $artifacts/last-run.log" >&2
  exit 1
fi
