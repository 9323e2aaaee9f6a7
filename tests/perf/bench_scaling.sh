#!/bin/bash
# Strong-scaling benchmark (not a test: it never fails on a time): high_velocity on 1 and 2 ranks at each spacing,
# reporting time per step, particle-steps per second, the strong-scaling efficiency from 1 to 2 ranks, and the share
# of the wall time spent in migration (MCSPHMigrate) and in the particle halo (MCSPHHaloBuild + MCSPHHaloUpdate),
# from -log_view (maximum over ranks). It also checks that both runs printed the same metrics (the halo reproduces
# one rank's arithmetic), so a fast but wrong parallel run cannot pass unnoticed.
#   bash tests/perf/bench_scaling.sh [BUILD_DIR] [T_END_S] [DX_M ...]
# Defaults: BUILD_DIR build, T_END_S 1.0e-6 (the first microsecond after contact), DX_M 0.12e-3.
# Other processes on the machine distort the figures (a rank that waits for a descheduled neighbour counts as halo
# time): note the load average printed with the results.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
tend="${2:-1.0e-6}"
shift 2 || shift $# || true
spacings=("$@")
[ ${#spacings[@]} -gt 0 ] || spacings=(0.12e-3)
out="${MCSPH_BENCH_KEEP:-$(mktemp -d)}"; mkdir -p "$out"
[ -n "${MCSPH_BENCH_KEEP:-}" ] || trap 'rm -rf "$out"' EXIT
mpiexec=${MPIEXEC:-mpiexec}
echo "high_velocity strong scaling to t = $tend s; load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
for dx in "${spacings[@]}"; do
  for n in 1 2; do
    "$mpiexec" --allow-run-as-root --oversubscribe -n $n "$build/mcsph" -mcsph_case high_velocity -mcsph_dx "$dx" -ts_max_time "$tend" \
      -mcsph_metrics_view ascii:"$out/m_${dx}_$n.txt" -log_view ascii:"$out/log_${dx}_$n.txt" > "$out/run_${dx}_$n.log"
  done
  awk -v dx="$dx" -v tend="$tend" '
    FNR == 1 { f++ }
    f <= 2 && $1 == "particles" { N = $2 }
    f <= 2 && $1 == "steps" { steps[f] = $2 }
    f <= 2 && $1 == "wall_s" { wall[f] = $2 }
    f > 2 && /^MCSPHMigrate / { mig[f - 2] = $4 }
    f > 2 && /^MCSPHHalo(Build|Update) / { halo[f - 2] += $4 }
    END {
      printf "dL = %g m: %d particles, %d steps\n", dx, N, steps[1]
      for (r = 1; r <= 2; r++) {
        pl = (r > 1) ? "s" : " "
        printf "  %d rank%s: %8.3f s, %7.3f ms/step, %.4g particle-steps/s, migration %4.1f%%, halo %4.1f%%\n", r, pl, wall[r], 1e3 * wall[r] / steps[r], N * steps[r] / wall[r], 100 * mig[r] / wall[r], 100 * halo[r] / wall[r]
      }
      printf "  strong-scaling efficiency 1 -> 2 ranks: %.0f%% (speed-up %.2f)\n", 100 * wall[1] / (2 * wall[2]), wall[1] / wall[2]
    }' "$out/m_${dx}_1.txt" "$out/m_${dx}_2.txt" "$out/log_${dx}_1.txt" "$out/log_${dx}_2.txt"
  if diff <(grep -v -E "wall_s|_per_s|cpu_s|setup_s|monitor_s" "$out/m_${dx}_1.txt") <(grep -v -E "wall_s|_per_s|cpu_s|setup_s|monitor_s" "$out/m_${dx}_2.txt") > /dev/null; then
    echo "  metrics of the 2-rank run identical to the 1-rank run: yes"
  else
    echo "  metrics of the 2-rank run identical to the 1-rank run: NO"
  fi
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
