#!/usr/bin/env bash
# Runs allgrasp on IBEX's kinematics benchmarks (../shared/data/ibex, not shipped with the
# project) and prints a table next to the IBEX figures of that folder's README.
#   bench/peer_suite.sh [BUILD_DIR] [TIME_LIMIT_SECONDS]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
limit="${2:-300}"
suite="$here/../shared/data/ibex"
if [ ! -d "$suite" ]; then
  echo "peer suite: $suite is absent (it is reference data of the developers, not shipped); skipping"
  exit 0
fi
cat <<'TABLE'
IBEX 2.9.1 (ibexsolve, CLP, defaults) on this machine, from the suite's README:
  Kin1 16 sol. 0.16 s | Bellido 8 sol. 1.4 s | Directkin 2 sol. 30 s | Pramanik 2 sol. 15 s
  cyclohexan3D 16 sol. 0.12 s | Dietmaier 54 sol., not finished in 300 s | Fourbar 2 + singular
  origin, not finished in 300 s | Fourbarbis not finished in 120 s | Synthesis not finished in 120 s
TABLE
"$build/bench/bench_systems" --time-limit "$limit" \
  --expect Kin1.bch=16 --expect Bellido.bch=8 --expect Directkin.bch=2 --expect Pramanik.bch=2 \
  --expect cyclohexan3D.bch=16 --expect Dietmaier.bch=54 --expect Fourbar.bch=3 \
  --expect Fourbarbis.bch=3 --expect Fourbar-icse.bch=3 --expect Fourbarbis-1.bch=1 \
  "$suite"/*.bch
