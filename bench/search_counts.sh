#!/usr/bin/env bash
# The counts of every benchmark's search on one thread, where they do not depend on timing:
# per file, status, solutions (certified), boxes, LPs and simplex pivots. Two builds that must
# search alike (a refactoring) print the same lines; seconds are left out on purpose.
# The files: bench/peer_suite.sh's (IBEX's kinematics files in ../shared/data/ibex when
# present, and bench/systems), solved as peer_suite.sh solves them, and bench/ma1_grasps.sh's
# MA-I grasps (../shared/data/ma1, when present).
#   bench/search_counts.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
allgrasp="$build/allgrasp"
[ -x "$allgrasp" ] || { echo "search_counts.sh: $allgrasp is missing" >&2; exit 2; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
runs=()
for name in Kin1.bch Bellido.bch Directkin.bch Pramanik.bch cyclohexan3D.bch Dietmaier.bch \
            Fourbar.bch Fourbarbis.bch Fourbar-icse.bch Fourbarbis-1.bch; do
  f="$here/../shared/data/ibex/$name"
  [ -f "$f" ] && runs+=("solve $f")
done
for f in "$here"/bench/systems/*.mbx; do runs+=("solve $f"); done
for name in grasp-points.yaml grasp-curve.yaml; do
  f="$here/../shared/data/ma1/$name"
  [ -f "$f" ] && runs+=("grasp $f")
done
printf '%-34s %-9s %9s %9s %7s %9s %10s\n' file status solutions certified boxes LPs pivots
for run in "${runs[@]}"; do
  read -r command file <<<"$run"
  "$allgrasp" "$command" "$file" --threads 1 --json "$out/r.json" 2>/dev/null
  python3 - "$out/r.json" "$(basename "$file")" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["stats"]
certified = sum(1 for x in r["solutions"] if x.get("certified"))
print("%-34s %-9s %9d %9d %7d %9d %10d" % (sys.argv[2], r["status"], len(r["solutions"]),
      certified, s["boxes_processed"], s["lp_solved"], s["lp_pivots"]))
PY
done
