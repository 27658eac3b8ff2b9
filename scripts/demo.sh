#!/usr/bin/env bash
# The README's examples: the MA-I hand's isolated-solution grasp (the paper's first experiment),
# then every inverse-kinematics solution of a planar 2R arm and the 16 postures of the 6R arm
# "kin1", each certified.
set -euo pipefail
build="${1:-build}"
cd "$(dirname "$0")/.."
ma1=../shared/data/ma1/grasp-points.yaml
if [ -f "$ma1" ]; then
  # The complete search takes 7-8 s on two cores; the limit only guards a slower
  # machine, where 'stopped' says the list may be partial.
  limit="${ALLGRASP_DEMO_TIME_LIMIT:-900}"
  echo "== $ma1: MA-I hand, ring and middle fingers coupled (every configuration; about 8 s)"
  "$build/allgrasp" grasp "$ma1" --table --time-limit "$limit"
  echo
else
  echo "== $ma1 is absent (the project's shared reference data): skipping the MA-I grasp"
fi
echo "== examples/planar-2r-ik.mbx: the two elbow postures (angles in radians)"
"$build/allgrasp" solve examples/planar-2r-ik.mbx --table
echo
echo "== bench/systems/kin1-6r.mbx: inverse kinematics of a 6R arm"
"$build/allgrasp" solve bench/systems/kin1-6r.mbx --table
