#!/usr/bin/env bash
# The README's main example: every inverse-kinematics solution of a planar 2R arm, then the
# 16 postures of the 6R arm "kin1", each certified.
set -euo pipefail
build="${1:-build}"
cd "$(dirname "$0")/.."
echo "== examples/planar-2r-ik.mbx: the two elbow postures (angles in radians)"
"$build/allgrasp" solve examples/planar-2r-ik.mbx --table
echo
echo "== bench/systems/kin1-6r.mbx: inverse kinematics of a 6R arm"
"$build/allgrasp" solve bench/systems/kin1-6r.mbx --table
