#!/usr/bin/env bash
# The sanitized runs of CI (docs/reliability.md): builds the project with clang and
#   address: AddressSanitizer + UndefinedBehaviorSanitizer (build-asan; also the libFuzzer
#            harnesses, which replay their corpora and every past crash in fuzz/),
#   thread:  ThreadSanitizer (build-tsan),
# then runs the parallel search with checkpoints under it, and (address) every fuzz input
# kept in fuzz/ through its harness. Any report fails the run.
#   scripts/sanitize.sh address|thread [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:?usage: scripts/sanitize.sh address|thread [BUILD_DIR]}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
case "$kind" in
  address)
    dir="${2:-build-asan}"
    flags=(-DALLGRASP_SANITIZE=address,undefined -DALLGRASP_FUZZ=ON)
    targets=(allgrasp fuzzers)
    ;;
  thread)
    dir="${2:-build-tsan}"
    flags=(-DALLGRASP_SANITIZE=thread)
    targets=(allgrasp)
    ;;
  *)
    echo "sanitize: unknown kind '$kind' (address or thread)" >&2
    exit 2
    ;;
esac
# More test programs (test_system, test_solver, test_app, ...) and a ctest -R pattern to run
# them, when there is time to build them: SANITIZE_TARGETS="test_system" SANITIZE_TESTS='^system\.'
read -r -a extra <<<"${SANITIZE_TARGETS:-}"
targets+=("${extra[@]}")
command -v clang++-14 >/dev/null || {
  echo "sanitize: needs clang++-14 and its sanitizer runtimes (Debian clang-14 libclang-rt-14-dev)" >&2
  exit 2
}
start=$(date +%s)
# -O1: the sanitizers' usual level (fast enough to run, quick to build); no ccache.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
  -DCMAKE_CXX_COMPILER=clang++-14 "${flags[@]}" >/dev/null
cmake --build "$dir" -j "$jobs" --target "${targets[@]}" -- --no-print-directory
built=$(date +%s)
# Reports name file:line through llvm-14's symbolizer, which Debian's llvm-14 installs off PATH.
symbolizer=""
[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ] &&
  symbolizer=":external_symbolizer_path=/usr/lib/llvm-14/bin/llvm-symbolizer"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1$symbolizer"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1$symbolizer"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1$symbolizer"
work="$dir/sanitize-run"
rm -rf "$work" && mkdir -p "$work"
program="$dir/allgrasp"
# The parallel search with checkpoints written every 10 ms while the workers run, then resumed
# from a stopped search's checkpoint (the same answer is the release tests' business; here any
# sanitizer report fails).
for system in bench/systems/kin1-6r.mbx bench/systems/cyclohexane.mbx \
  bench/systems/planar-3rpr-forward-kinematics.mbx examples/planar-2r-ik.mbx; do
  name="$(basename "$system" .mbx)"
  "$program" solve "$system" --threads 3 --checkpoint "$work/$name.checkpoint" \
    --checkpoint-interval 0.01 --json "$work/$name.json" 2>>"$work/solve.log"
  "$program" solve "$system" --threads 2 --max-boxes 5 --checkpoint "$work/$name-stopped.checkpoint" \
    --json /dev/null 2>>"$work/solve.log"
  "$program" solve "$system" --threads 3 --resume "$work/$name-stopped.checkpoint" \
    --checkpoint "$work/$name-stopped.checkpoint" --checkpoint-interval 0.01 \
    --json "$work/$name-resumed.json" 2>>"$work/solve.log"
done
# The MPI coordinator beside each rank's workers (thread: the threads' hand-offs; address: its
# buffers): three ranks of two workers, checkpoints every 10 ms, then one resumed from a stopped
# MPI search's checkpoint. OpenMPI refuses to run as root (CI) unless told.
# OpenMPI does not free all it allocates by MPI_Finalize: leak checks are off for these runs.
# The ranks talk through shared memory (btl self,vader, no single-copy kernel calls, which
# containers may forbid): OpenMPI's TCP transport takes its own two locks in both orders
# (mca_btl_tcp_add_procs, mca_btl_tcp_proc_remove), a lock-order report of ThreadSanitizer's
# inside OpenMPI, not in allgrasp.
if command -v mpirun >/dev/null; then (
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}"
  mpi=(mpirun -np 3 --oversubscribe --mca btl self,vader --mca btl_vader_single_copy_mechanism none)
  "${mpi[@]}" "$program" solve bench/systems/kin1-6r.mbx --threads 2 --checkpoint \
    "$work/mpi.checkpoint" --checkpoint-interval 0.01 --json "$work/mpi.json" 2>>"$work/solve.log"
  "${mpi[@]}" "$program" solve bench/systems/cyclohexane.mbx --threads 2 --max-boxes 8 \
    --checkpoint "$work/mpi-stopped.checkpoint" --json /dev/null 2>>"$work/solve.log"
  "${mpi[@]}" "$program" solve bench/systems/cyclohexane.mbx --threads 2 --resume \
    "$work/mpi-stopped.checkpoint" --json "$work/mpi-resumed.json" 2>>"$work/solve.log"
) else
  echo "sanitize $kind: no mpirun, the MPI runs are skipped" >&2
fi
if [ -n "${SANITIZE_TESTS:-}" ]; then
  (cd "$dir" && ctest -j "$jobs" -R "$SANITIZE_TESTS" --output-on-failure)
fi
if [ "$kind" = address ]; then
  # Every seed, corpus input and past crash once through its harness (a regression is a crash,
  # or an input slower than the fuzzers' own limit: fuzz/regressions/minibex holds a timeout).
  for harness in minibex hand_yaml grasp_yaml checkpoint robot_description; do
    inputs=()
    for folder in "fuzz/seeds/$harness" "fuzz/corpus/$harness" "fuzz/regressions/$harness"; do
      [ -d "$folder" ] && inputs+=("$folder")
    done
    [ ${#inputs[@]} -eq 0 ] && continue
    "$dir/fuzz/${harness}_fuzzer" -runs=0 -timeout=20 -rss_limit_mb=4096 "${inputs[@]}" \
      >"$work/fuzz-$harness.log" 2>&1 || { tail -n 40 "$work/fuzz-$harness.log"; exit 1; }
  done
fi
echo "sanitize $kind: built in $((built - start)) s, tests in $(($(date +%s) - built)) s"
