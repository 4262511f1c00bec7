#!/usr/bin/env bash
# The layering rules of docs/architecture.md, checked on the tree and the
# binaries: a library in services/ includes only headers that live in
# services/ (or system and generated headers), and the processes that never
# solve an MPC do not link Ipopt.
# Usage: check-layers.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1
bin=$2
failures=0

# Every project header a services/ file includes must be found under services/.
while IFS= read -r line; do
  file=${line%%:*}
  header=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$line")
  [[ -e "$(dirname "$file")/$header" ]] && continue  # next to the file (private header)
  if compgen -G "$src/services/*/include/$header" >/dev/null ||
     compgen -G "$src/services/*/src/$header" >/dev/null; then
    continue
  fi
  case $header in mpcg_idl/*) continue ;; esac  # generated from idl/
  echo "layers: $file includes \"$header\", which is not a services/ header" >&2
  failures=$((failures + 1))
done < <(cd "$src" && grep -rn --include='*.cpp' --include='*.hpp' --include='*.h' '#include "' services | sed 's/:[0-9]*:/:/')

for process in vehicle_sim low_level_controller; do
  if ldd "$bin/$process" | grep -qi ipopt; then
    echo "layers: $bin/$process links Ipopt (it never solves an MPC)" >&2
    failures=$((failures + 1))
  fi
done

if ((failures > 0)); then
  echo "layers: $failures violation(s)" >&2
  exit 1
fi
echo "layers: services/ includes only services/ headers; vehicle_sim and low_level_controller link no Ipopt"
