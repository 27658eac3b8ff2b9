#!/usr/bin/env bash
# What `grasp --collision-free` costs and what it finds (issue 29): each grasp solved REPEAT
# times with --collisions (classification only: the search of a run without flags) and with
# --collision-free, alternating, printing per run the wall seconds, boxes, solution boxes and how
# many configurations (solutions, and path points of curves) are free, colliding or unknown,
# then per grasp the ratio of the median seconds. Grasps: the MA-I reference grasps of
# ../shared/data/ma1 (when present) and the shipped planted Allegro grasp.
#   bench/collision_cost.sh [BUILD_DIR] [THREADS] [REPEAT]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
threads="${2:-2}"
repeat="${3:-3}"
data="$here/../shared/data/ma1"
grasps=("$here/examples/allegro-grasp.yaml")
if [ -d "$data" ]; then
  grasps=("$data/grasp-points.yaml" "$data/grasp-curve.yaml" "${grasps[@]}")
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
printf '%-20s %-16s %8s %7s %9s %-32s %-32s\n' grasp flag seconds boxes solutions \
  "solutions free/colliding/unknown" "path points free/colliding/unknown"
for g in "${grasps[@]}"; do
  name="$(basename "$g")"
  for ((k = 0; k < repeat; ++k)); do
    for flag in --collisions --collision-free; do
      "$build/allgrasp" grasp "$g" --threads "$threads" $flag --json "$out/r.json" 2>/dev/null
      python3 - "$out/r.json" "$name" "$flag" >>"$out/rows" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
def count(items):
    c = {"free": 0, "colliding": 0, "unknown": 0}
    for i in items:
        c[i["collision"]] += 1
    return "%d/%d/%d" % (c["free"], c["colliding"], c["unknown"])
points = [p for c in r["components"] for p in c.get("path", [])]
print("%-20s %-16s %8.2f %7d %9d %-32s %-32s" % (sys.argv[2], sys.argv[3],
      r["stats"]["wall_seconds"], r["stats"]["boxes_processed"], len(r["solutions"]),
      count(r["solutions"]), count(points)))
PY
      tail -1 "$out/rows"
    done
  done
  python3 - "$out/rows" "$name" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l.split()[0] == sys.argv[2]]
median = {f: statistics.median(float(r[2]) for r in rows if r[1] == f)
          for f in ("--collisions", "--collision-free")}
print("%-20s median seconds: classification only %.2f, --collision-free %.2f, ratio %.3f" % (
      sys.argv[2], median["--collisions"], median["--collision-free"],
      median["--collision-free"] / median["--collisions"]))
PY
done
