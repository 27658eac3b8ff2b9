#!/usr/bin/env bash
# Side-by-side peer benchmark: allgrasp against IBEX's ibexsolve and PHCpack's blackbox solver
# on IBEX's kinematics files with a known count (../shared/data/ibex, reference data of the
# developers, not shipped) and on the project's bench/systems. One process at a time, the three
# solvers alternating file by file, each repetition in a rotated order, one core each
# (allgrasp --threads 1; ibexsolve and phc -b are sequential). Times are CPU seconds (user +
# system) of the whole process, from bench/cpu_time.py (the kernel's accounting, to the
# microsecond: GNU time's 0.01 s made ratios of the smallest files meaningless); the table
# gives medians over the repetitions,
# and each peer's median divided by allgrasp's (above 1: allgrasp is faster).
#
#   bench/peer_suite.sh [BUILD_DIR] [TIME_LIMIT_SECONDS] [--repetitions N] [--only NAME]...
#                       [--shared DIR]   (the developers' shared folder, default ../shared)
#
# ibexsolve is ../shared/peers/ibex/ibexsolve (skipped with a note when absent or unable to
# run). PHCpack's phc is Debian's phcpack, installed here with apt-get when missing (not by
# make test); its complex solutions are filtered by build/bench/minibex_to_phc to the real
# ones in the file's domain that satisfy every constraint. PHCpack proves nothing, so its
# certified column is "-". The time limit is on CPU seconds: a run that used more counts as
# stopped and shows its time with ">" (each solver is also cut off after eight times the limit
# on the clock, which a loaded machine needs).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
limit=300
repetitions=3
only=()
shared="$here/../shared"
positional=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) repetitions="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    --shared) shared="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    -*) echo "peer_suite.sh: unknown option $1" >&2; exit 2 ;;
    *)
      if [ $positional -eq 0 ]; then build="$1"; else limit="$1"; fi
      positional=$((positional + 1)); shift ;;
  esac
done
case "$repetitions" in ''|*[!0-9]*|0) echo "peer_suite.sh: --repetitions wants a positive integer, not '$repetitions'" >&2; exit 2 ;; esac
case "$limit" in ''|*[!0-9.]*) echo "peer_suite.sh: the time limit wants seconds, not '$limit'" >&2; exit 2 ;; esac
allgrasp="$build/allgrasp"
converter="$build/bench/minibex_to_phc"
for tool in "$allgrasp" "$converter"; do
  [ -x "$tool" ] || { echo "peer_suite.sh: $tool is missing (make bench BUILD=$build)" >&2; exit 2; }
done
python="$(command -v python3)" || { echo "peer_suite.sh: python3 is needed to read allgrasp's JSON" >&2; exit 2; }
timer=("$python" "$here/bench/cpu_time.py")

ibex="$shared/peers/ibex/ibexsolve"
ibex_note=""
if [ ! -x "$ibex" ]; then
  ibex_note="ibexsolve absent ($ibex): its columns are empty"
  ibex=""
elif ! "$ibex" --version > /dev/null 2>&1; then
  ibex_note="ibexsolve does not run here (its README lists the libraries it needs): its columns are empty"
  ibex=""
fi
phc_note=""
if ! command -v phc > /dev/null; then
  echo "peer_suite.sh: installing Debian's phcpack for PHCpack's side" >&2
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get install -y --no-install-recommends phcpack > /dev/null 2>&1 || true
fi
command -v phc > /dev/null || phc_note="phc absent and not installable: its columns are empty"

# The files and their known counts.
files=()
declare -A expected
suite="$shared/data/ibex"
if [ -d "$suite" ]; then
  for entry in Kin1.bch=16 Bellido.bch=8 Directkin.bch=2 Pramanik.bch=2 cyclohexan3D.bch=16 \
               Dietmaier.bch=54 Fourbar.bch=3 Fourbarbis.bch=3 Fourbar-icse.bch=3 Fourbarbis-1.bch=1; do
    name="${entry%%=*}"
    [ -f "$suite/$name" ] || continue
    files+=("$suite/$name"); expected["$suite/$name"]="${entry#*=}"
  done
else
  echo "peer suite: $suite is absent (reference data of the developers, not shipped); bench/systems only"
fi
for f in "$here"/bench/systems/*.mbx; do
  files+=("$f")
  expected["$f"]="$(sed -n 's|^// expected-solutions: *\([0-9]*\).*|\1|p' "$f" | head -1)"
done
if [ ${#only[@]} -gt 0 ]; then
  kept=()
  for f in "${files[@]}"; do
    for o in "${only[@]}"; do [ "$(basename "$f")" = "$o" ] && kept+=("$f"); done
  done
  files=("${kept[@]}")
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Each run appends "solver file count certified status seconds" to $work/runs.
# cpu_time.py's line ("U S").
cpu_seconds() { tail -1 "$1" | awk '{printf "%.4f", $1 + $2}'; }
# "stopped" when the run used more CPU seconds than the limit, else the given status.
within_limit() { awk -v t="$1" -v l="$limit" -v s="$2" 'BEGIN { print (t > l ? "stopped" : s) }'; }
wall_limit=$(awk -v l="$limit" 'BEGIN { print 8 * l }')

run_allgrasp() {
  local f="$1"
  "${timer[@]}" "$work/time" "$allgrasp" solve "$f" --threads 1 \
    --time-limit "$wall_limit" --json "$work/out.json" > /dev/null 2> "$work/err" || true
  if [ ! -s "$work/out.json" ]; then
    echo "allgrasp $f ? ? failed $(cpu_seconds "$work/time")" >> "$work/runs"; return
  fi
  local t; t="$(cpu_seconds "$work/time")"
  "$python" - "$work/out.json" "$f" "$t" "$limit" >> "$work/runs" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["solutions"]
status = "stopped" if float(sys.argv[3]) > float(sys.argv[4]) else r["status"]
print("allgrasp", sys.argv[2], len(s), sum(1 for x in s if x.get("certified")), status, sys.argv[3])
PY
  rm -f "$work/out.json"
}

run_ibex() {
  local f="$1"
  if [ -z "$ibex" ]; then echo "ibex $f - - absent 0" >> "$work/runs"; return; fi
  "${timer[@]}" "$work/time" "$ibex" "$f" -o "$work/out.cov" --timeout="$wall_limit" \
    > "$work/ibex.txt" 2>&1 || true
  local sol unk bnd status
  sol=$(sed -n 's/.*number of solution boxes:[^0-9]*\([0-9]*\).*/\1/p' "$work/ibex.txt" | head -1)
  unk=$(sed -n 's/.*number of unknown boxes:[^0-9]*\([0-9]*\).*/\1/p' "$work/ibex.txt" | head -1)
  bnd=$(sed -n 's/.*number of boundary boxes:[^0-9]*\([0-9]*\).*/\1/p' "$work/ibex.txt" | head -1)
  status=stopped
  grep -q "solving successful" "$work/ibex.txt" && status=complete
  # ibexsolve prints "--" for none.
  grep -q "number of solution boxes" "$work/ibex.txt" || status=failed
  local t; t="$(cpu_seconds "$work/time")"
  status="$(within_limit "$t" "$status")"
  echo "ibex $f $(( ${sol:-0} + ${unk:-0} + ${bnd:-0} )) ${sol:-0} $status $t" >> "$work/runs"
  rm -f "$work/out.cov"
}

run_phc() {
  local f="$1"
  if [ -n "$phc_note" ]; then echo "phc $f - - absent 0" >> "$work/runs"; return; fi
  if ! "$converter" "$f" > "$work/in.phc" 2> "$work/err"; then
    echo "phc $f - - refused 0" >> "$work/runs"; return
  fi
  rm -f "$work/out.phc"
  local status=complete
  ( cd "$work" && "${timer[@]}" "$work/time" timeout "$wall_limit" phc -b in.phc out.phc \
      > /dev/null 2>&1 ) || status=stopped
  local t; t="$(cpu_seconds "$work/time" 2> /dev/null || echo 0)"
  status="$(within_limit "$t" "$status")"
  local count="?"
  if [ "$status" = complete ] && [ -s "$work/out.phc" ]; then
    count=$("$converter" "$f" --count "$work/out.phc" 2> /dev/null | awk '{print $2}') || count="?"
  fi
  echo "phc $f ${count:-?} - $status $t" >> "$work/runs"
}

solvers=(allgrasp ibex phc)
for ((rep = 0; rep < repetitions; ++rep)); do
  for f in "${files[@]}"; do
    for ((k = 0; k < 3; ++k)); do
      s="${solvers[$(( (k + rep) % 3 ))]}"
      "run_$s" "$f"
    done
  done
  echo "peer suite: repetition $((rep + 1)) of $repetitions done" >&2
done

echo "Peer suite, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg);"
echo "$repetitions repetitions, time limit $limit s; CPU seconds (median), found (certified)."
[ -n "$ibex_note" ] && echo "Note: $ibex_note"
[ -n "$phc_note" ] && echo "Note: $phc_note"
"$python" - "$work/runs" "${files[@]}" <<PY
import statistics, sys, os
runs = {}
for line in open(sys.argv[1]):
    solver, f, count, certified, status, seconds = line.split()
    runs.setdefault((solver, f), []).append((count, certified, status, float(seconds)))
expected = {$(for f in "${files[@]}"; do printf '"%s": "%s", ' "$f" "${expected[$f]}"; done)}
def cell(solver, f):
    r = runs.get((solver, f), [])
    if not r or r[0][2] in ("absent", "refused"):
        return ("-", None, r[0][2] if r else "")
    t = statistics.median(x[3] for x in r)
    stopped = any(x[2] != "complete" for x in r)
    counts = sorted(set(x[0] for x in r))
    certs = sorted(set(x[1] for x in r))
    found = "/".join(counts) + ("" if certs == ["-"] else " (" + "/".join(certs) + ")")
    return (found, t, "stopped" if stopped else "")
header = "| system | known | allgrasp | s | IBEX | s | ratio | PHCpack | s | ratio |"
print(header)
print("|" + "---|" * 10)
ratios = {"ibex": [], "phc": []}
for f in sys.argv[2:]:
    row = [os.path.basename(f), expected.get(f, "?") or "?"]
    a = cell("allgrasp", f)
    row += [a[0], ("> " if a[2] else "") + ("%.3g" % a[1] if a[1] is not None else "-")]
    for peer in ("ibex", "phc"):
        p = cell(peer, f)
        row += [p[0], ("> " if p[2] == "stopped" else "") + ("%.3g" % p[1] if p[1] is not None else "-")]
        if a[1] and p[1] is not None and a[1] > 0:
            ratio = p[1] / a[1]
            row.append(("≥ " if p[2] == "stopped" and not a[2] else "") + "%.2f" % ratio)
            if not a[2] and not p[2]:
                ratios[peer].append(ratio)
        else:
            row.append("-")
    print("| " + " | ".join(row) + " |")
for peer, name in (("ibex", "IBEX"), ("phc", "PHCpack")):
    r = ratios[peer]
    if r:
        g = 1.0
        for x in r: g *= x
        print("%s / allgrasp, geometric mean over %d files both completed: %.2f (min %.2f)"
              % (name, len(r), g ** (1 / len(r)), min(r)))
PY
