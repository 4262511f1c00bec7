#!/bin/sh
# The out-of-tree build of clients/examples/nav_feeder.c exactly as
# docs/integration.md writes it down, in a scratch directory; then its
# --help must print the usage and exit 0.
# Usage: nav_feeder_out_of_tree.sh SOURCE_DIR SCRATCH_DIR
set -eu
MPCG=$1
scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
cd "$scratch"
mkdir -p feeder/mpcg_idl/cyclone && cd feeder
idlc -x final -o mpcg_idl/cyclone "$MPCG/idl/mpcg.idl"
cc -std=c11 -Wall -I. -o nav_feeder "$MPCG/clients/examples/nav_feeder.c" \
   mpcg_idl/cyclone/mpcg.c -lddsc
./nav_feeder --help > help.txt
grep -q '^Usage: nav_feeder \[domain\] \[vehicle_id\] \[samples\]' help.txt
echo "nav_feeder built outside the tree; --help exits 0"
