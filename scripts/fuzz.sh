#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer into build-fuzz/, and runs each for
# SECONDS_PER_TARGET (default 60) on a copy of its seed corpus.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# Prints per target: executions, coverage (cov, ft) and corpus size; exits
# non-zero if any target crashed or broke an invariant (the inputs are kept
# in build-fuzz/fuzz-artifacts/<target>/). Installs clang (apt) if missing.
# The same runs under ctest: ctest --test-dir build-fuzz -L fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
start=$(date +%s)

./scripts/install-deps.sh
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz: installing clang and libFuzzer" >&2
  as_root=()
  [[ $(id -u) -eq 0 ]] || as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y --no-install-recommends clang libclang-rt-dev
fi

# -O1 -g with assertions on (no NDEBUG): Eigen's and ours check too.
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DMPCG_FUZZ=ON -DMPCG_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g" \
  -DMPCG_FUZZ_SECONDS="$seconds" >/dev/null
nice cmake --build build-fuzz -j"$(nproc)" --target mpcg_fuzzers
built=$(date +%s)

targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(fuzz_message_checks fuzz_guidance_service fuzz_low_level_service
    fuzz_scenario_config fuzz_tuning_config fuzz_log_csv)
fi
declare -A dicts=([fuzz_scenario_config]=yaml.dict [fuzz_tuning_config]=yaml.dict
  [fuzz_log_csv]=csv.dict)

failed=()
summary=()
for target in "${targets[@]}"; do
  dict=${dicts[$target]:-}
  export MPCG_FUZZ_ARTIFACTS=$PWD/build-fuzz/fuzz-artifacts/$target
  if line=$(tests/fuzz/run_fuzzer.sh "build-fuzz/fuzz/$target" "tests/fuzz/corpus/$target" \
    "$seconds" ${dict:+tests/fuzz/$dict}); then
    summary+=("$line")
  else
    summary+=("$line")
    failed+=("$target")
  fi
  echo "$line"
done

end=$(date +%s)
echo
echo "== fuzz summary ($seconds s per target; build $((built - start)) s, total $((end - start)) s)"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]} > 0)); then
  echo "fuzz: FAILED: ${failed[*]} (inputs in build-fuzz/fuzz-artifacts/)" >&2
  exit 1
fi
echo "fuzz: no crashes"
