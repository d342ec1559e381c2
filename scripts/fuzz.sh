#!/usr/bin/env bash
# Builds the `fuzz` preset (clang, ASan + UBSan, libFuzzer) and runs each harness of fuzz/ in
# turn, on one core, with its seed corpus (fuzz/corpus/NAME) and dictionary, for a time or a
# number of executions. Stops with a non-zero status at the first harness that finds a crash, a
# sanitizer report, a leak, a timeout or an out-of-memory input (libFuzzer writes the input to
# build/fuzz/artifacts/); prints per harness the executions, exec/s, coverage and features.
#
# Usage: scripts/fuzz.sh [SECONDS_EACH | --runs N] [HARNESS...]
#   SECONDS_EACH  time per harness (default 60)
#   --runs N      N executions per harness instead (-runs=N)
#   HARNESS       some of: scene gmsh vtk vtu stl obj check (default: all)
# Environment: FUZZ_NO_BUILD=1 skips the build; FUZZ_ARGS adds libFuzzer flags.
# New inputs go to build/fuzz/corpus/NAME (not to the committed seeds); docs/reliability.md
# "Fuzzing" gives the figures of a 10^6-execution run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

budget=(-max_total_time=60)
what="60 s each"
# A hang makes libFuzzer's timeout handler deadlock now and then (it allocates in a signal
# handler under ASan): a wall-clock limit per harness so that CI cannot hang.
wall=$((60 + 300))
if [[ $# -gt 0 && "$1" == "--runs" ]]; then
  [[ $# -ge 2 && "$2" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --runs needs a number" >&2; exit 2; }
  budget=(-runs="$2"); what="$2 executions each"; wall=$((24 * 3600)); shift 2
elif [[ $# -gt 0 && "$1" =~ ^[0-9]+$ ]]; then
  budget=(-max_total_time="$1"); what="$1 s each"; wall=$(($1 + 300)); shift
fi
all=(scene gmsh vtk vtu stl obj check)
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=("${all[@]}")

build="$root/build/fuzz"
if [[ "${FUZZ_NO_BUILD:-0}" != 1 ]]; then
  [[ -f "$build/CMakeCache.txt" ]] || cmake --preset fuzz
  cmake --build --preset fuzz -j2 --target fuzzers
fi

# One thread per harness (build_model's OpenMP kernels), sanitizers stop at the first report.
export OMP_NUM_THREADS=1
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=0:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# libomp's own leak (fuzz/lsan.supp, docs/reliability.md).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp}"
mkdir -p "$build/artifacts" "$build/logs"

summary=()
status=0
for h in "${harnesses[@]}"; do
  exe="$build/fuzz/fuzz_$h"
  [[ -x "$exe" ]] || { echo "fuzz.sh: no harness $exe (one of: ${all[*]})" >&2; exit 2; }
  case "$h" in
    scene) opts=(-dict="$root/fuzz/scene.dict" -max_len=4096 -timeout=30) ;;
    # build_model is slow per input: small inputs, and a longer timeout.
    check) opts=(-dict="$root/fuzz/scene.dict" -max_len=4096 -timeout=120) ;;
    *) opts=(-dict="$root/fuzz/mesh.dict" -max_len=8192 -timeout=30) ;;
  esac
  corpus="$build/corpus/$h"
  mkdir -p "$corpus"
  log="$build/logs/fuzz_$h.log"
  echo "== fuzz_$h ($what) -> $log"
  rc=0
  # shellcheck disable=SC2086
  timeout -k 10 "$wall" "$exe" "$corpus" "$root/fuzz/corpus/$h" "${opts[@]}" "${budget[@]}" -rss_limit_mb=2048 \
    -report_slow_units=5 -print_final_stats=1 -artifact_prefix="$build/artifacts/fuzz_$h-" ${FUZZ_ARGS:-} \
    >"$log" 2>&1 || rc=$?
  if [[ $rc -eq 124 || $rc -eq 137 ]]; then
    echo "fuzz.sh: fuzz_$h ran past ${wall} s: an input hangs (libFuzzer's timeout handler deadlocked)" >&2
  fi
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | awk '{print $2}' | tail -1 || true)
  speed=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | awk '{print $2}' | tail -1 || true)
  rss=$(grep -oE 'stat::peak_rss_mb: *[0-9]+' "$log" | awk '{print $2}' | tail -1 || true)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p' <<<"$last")
  line=$(printf '%-12s %10s execs %7s exec/s  cov %5s  ft %6s  corpus %-10s rss %5s MB  exit %s' \
    "fuzz_$h" "${execs:-?}" "${speed:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "$rc")
  echo "$line"
  summary+=("$line")
  if [[ $rc -ne 0 ]]; then
    echo "fuzz.sh: fuzz_$h failed (exit $rc); the input is in $build/artifacts/; the end of $log:" >&2
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written|deadly|timeout|out-of-memory' "$log" | head -20 >&2 || true
    status=$rc
    break
  fi
done
echo "== summary ($what)"
printf '%s\n' "${summary[@]}"
exit $status
