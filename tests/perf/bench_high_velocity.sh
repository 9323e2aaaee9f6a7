#!/bin/bash
# Benchmark (not a test: it never fails on a time): high_velocity at the paper's resolution (dL = 0.12 mm),
# reporting the wall time, particle-steps per second (in all and per rank), pair evaluations per second, the peak
# memory (PETSc's -memory_view: the largest process and all of them, and per particle), and the share of the wall
# time of every stage, scheme stage and monitor (-log_view events, maximum over ranks).
#   bash tests/perf/bench_high_velocity.sh [BUILD_DIR] [--whole] [--ranks N] [extra mcsph options]
# Default: the first 1.0 us after contact on one rank. --whole: the run users run, to 8 us (the case's end time).
# --ranks N: under mpiexec with N ranks. The memory per particle here includes the fixed cost of the process (about
# 120 MB); bench_memory.sh measures the cost per particle beyond it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$here/build"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  build="$1"
  shift
fi
tend=(-ts_max_time 1.0e-6)
ranks=1
while [ $# -gt 0 ]; do
  case "$1" in
  --whole) tend=(); shift ;;
  --ranks) ranks="$2"; shift 2 ;;
  *) break ;;
  esac
done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
launch=()
[ "$ranks" -eq 1 ] || launch=("${MPIEXEC:-mpiexec}" --oversubscribe -n "$ranks")
"${launch[@]}" "$build/mcsph" -mcsph_case high_velocity "${tend[@]}" -mcsph_metrics_view ascii:"$out/metrics.txt" \
  -log_view ascii:"$out/log.txt" -memory_view "$@" > "$out/run.log"
get() { awk -v k="$1" '$1 == k { print $2 }' "$out/metrics.txt"; }
ps=$(get particle_steps_per_s)
pe=$(get pair_evaluations_per_s)
n=$(get particles)
echo "high_velocity benchmark: $n particles, $(get steps) steps to $(get time_us) us, wall $(get wall_s) s" \
  "($ranks rank(s); load average before the end: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores)"
awk -v ps="$ps" -v pe="$pe" -v r="$ranks" 'BEGIN {
  printf "  particle-steps per second   %.4g   (%.4g per rank; %.2f x the 4e6 per core target, %.1f x PySPH impact.py 1e5)\n", ps, ps / r, ps / r / 4e6, ps / r / 1e5
  printf "  pair evaluations per second %.4g\n", pe
}'
awk -v n="$n" '/^Maximum \(over computational time\) process memory:/ {
  printf "  peak memory                 %.1f MB in all, %.1f MB the largest rank, %.0f bytes per particle (fixed cost included)\n", $8 / 1e6, $10 / 1e6, $8 / n
}' "$out/run.log"
echo "  wall time by event (-log_view, maximum over ranks; events nest, so shares add to more than 100%):"
awk '/^Time \(sec\):/ { total = $3 }
  /^MCSPH/ { t[$1] = $4; order[++k] = $1 }
  END { for (i = 1; i <= k; i++) printf "    %-24s %10.3f s %6.1f%%\n", order[i], t[order[i]], 100 * t[order[i]] / total }' "$out/log.txt"
