#!/bin/bash
# Compares two builds' results (not a test: a tool for changes meant to keep every result). Runs short cases on 1
# and 2 ranks with each build and compares the metrics files with the timing lines masked: "same" or "DIFF" per
# case and rank count, and the differing lines.
#   bash tests/perf/compare_builds.sh OLD_BUILD NEW_BUILD [WORK_DIR]
# Exit status 1 when some case differs. The conventional case runs on one rank, so that a build from before the
# conventional scheme read the halo (it refuses more) can be compared.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
old="$1" new="$2" work="${3:-$(mktemp -d)}"
opts="$here/options"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
cases=(
  "hv|1 2|-mcsph_case high_velocity -mcsph_dx 0.4e-3 -ts_max_time 0.5e-6"
  "hv_remedy|1 2|-mcsph_case high_velocity -mcsph_velocity 6000 -mcsph_dx 0.5e-3 -ts_max_time 0.3e-6 -options_file $opts/strong_shock_remedy.opts"
  "lv|1 2|-mcsph_case low_velocity -mcsph_dx 0.5e-3 -ts_max_time 0.5e-6"
  "pi|1 2|-mcsph_case plate_impact -mcsph_dx 0.2e-3 -ts_max_time 0.3e-6"
  "conventional|1|-mcsph_case high_velocity -mcsph_scheme conventional -mcsph_dx 0.4e-3 -ts_max_time 0.5e-6"
  "corrected|1 2|-mcsph_case high_velocity -mcsph_dx 0.4e-3 -ts_max_time 0.3e-6 -mcsph_gradient_correction linear -mcsph_energy_velocity centred -mcsph_density_update motion -mcsph_jaumann_velocity new"
  "sod|1 2|-options_file $opts/scenes/sod.opts -mcsph_scene_end_time 0.02"
  "plate|1 2|-options_file $opts/scenes/oscillating_plate.opts -mcsph_scene_end_time 0.01 -options_file $opts/tension_remedy.opts"
  "rings|1 2|-options_file $opts/scenes/rubber_rings.opts -mcsph_left_dx 0.002 -mcsph_right_dx 0.002 -mcsph_scene_end_time 0.001"
)
fail=0
for c in "${cases[@]}"; do
  IFS='|' read -r name ranks args <<< "$c"
  for np in $ranks; do
    for b in old new; do
      bin="$old/mcsph"
      [ "$b" = new ] && bin="$new/mcsph"
      d="$work/$b-$name-$np"
      mkdir -p "$d"
      # shellcheck disable=SC2086
      (cd "$d" && mpiexec -n "$np" "$bin" $args -mcsph_monitor_progress 0 -mcsph_metrics_view ascii:m.txt > out.txt 2>&1) ||
        echo "run failed: $b $name on $np rank(s) ($d/out.txt)"
      grep -v -E "wall_s|_per_s|cpu_s|setup_s|monitor_s" "$d/m.txt" > "$d/m.cmp" 2> /dev/null
    done
    if [ -s "$work/new-$name-$np/m.cmp" ] && cmp -s "$work/old-$name-$np/m.cmp" "$work/new-$name-$np/m.cmp"; then
      echo "same $name, $np rank(s)"
    else
      echo "DIFF $name, $np rank(s):"
      diff "$work/old-$name-$np/m.cmp" "$work/new-$name-$np/m.cmp" | sed 's/^/  /'
      fail=1
    fi
  done
done
exit $fail
