#!/bin/bash
# Memory benchmark (not a test: it never fails on a size): high_velocity at two spacings for a few steps on RANKS
# ranks, with PETSc's -memory_view (the peak resident memory of every process). Reports the peak memory of each run
# in all and on the largest rank, the cost per particle beyond the fixed cost of the processes (the slope between
# the two runs), and the rate of the large run.
#   bash tests/perf/bench_memory.sh [BUILD_DIR] [RANKS] [STEPS] [DX_SMALL DX_LARGE]
# Defaults: BUILD_DIR build, RANKS 2, STEPS 60 (the first steps hold the first builds: fewer understate the rate),
# DX 0.12e-3 (12,539 particles) and 0.0135e-3 (979,142).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
ranks="${2:-2}"
steps="${3:-60}"
dxs=("${4:-0.12e-3}" "${5:-0.0135e-3}")
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "high_velocity memory, $steps steps on $ranks rank(s); load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for k in 0 1; do
  "${MPIEXEC:-mpiexec}" --oversubscribe -n "$ranks" "$build/mcsph" -mcsph_case high_velocity -mcsph_dx "${dxs[$k]}" \
    -ts_max_steps "$steps" -mcsph_metrics_view ascii:"$out/m$k.txt" -memory_view > "$out/run$k.log"
done
awk -v r="$ranks" '
  FNR == 1 { f++; k = int((f + 1) / 2) } # files: metrics and log of the small run, then of the large one
  $1 == "particles" { n[k] = $2 }
  $1 == "particle_steps_per_s" { ps[k] = $2 }
  /^Maximum \(over computational time\) process memory:/ { tot[k] = $8; big[k] = $10 }
  END {
    for (k = 1; k <= 2; k++)
      printf "  %9d particles: peak %8.1f MB in all, %8.1f MB the largest rank, %.4g particle-steps/s per rank\n", n[k], tot[k] / 1e6, big[k] / 1e6, ps[k] / r
    printf "  beyond the fixed cost: %.0f bytes per particle ((%.1f - %.1f) MB / (%d - %d) particles)\n", (tot[2] - tot[1]) / (n[2] - n[1]), tot[2] / 1e6, tot[1] / 1e6, n[2], n[1]
  }' "$out/m0.txt" "$out/run0.log" "$out/m1.txt" "$out/run1.log"
