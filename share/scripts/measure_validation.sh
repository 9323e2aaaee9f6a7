#!/bin/bash
# Reproduces the measured figures of docs/validation/plate_impact.md, high_velocity.md and low_velocity.md and of
# docs/performance.md ("Energy against steps"): every run, its command, and the metrics the tables quote, printed as
# "run: name value ..." lines (the metrics file of each run is kept in OUT).
#   bash share/scripts/measure_validation.sh [BUILD_DIR] [OUT_DIR] [quick|all]
# quick (default): the plate-impact rows and the coarse high_velocity runs (about 10 minutes on one core);
# all: also the paper-resolution high_velocity and the fine low_velocity runs (about 45 minutes more).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
out="${2:-$PWD/mcsph_measurements}"
what="${3:-quick}"
mkdir -p "$out"
cd "$here"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

run() {
  local name="$1"
  shift
  "$build/mcsph" "$@" -mcsph_metrics_view ascii:"$out/$name.txt" > "$out/$name.log" 2>&1 || echo "$name: exit $? (see $out/$name.log)"
  printf '%s:' "$name"
  awk '$1 ~ /^(steps|wall_s|energy_error_rel|particle_steps_per_s|min_pair_distance_rel|max_density_ratio|elastic_speed_m_s|elastic_sigma_xx_GPa|plastic_speed_m_s|plastic_sigma_xx_GPa|plastic_rho_kg_m3|overshoot_rel|P1_GPa|P2_GPa|d_cra_cm|L_extn_cm|L_proj_cm|peak_tension_sigma_xx_GPa|peak_tension_particle_GPa|L_extn_axis_all_cm|L_proj_all_cm|low_neighbour_fraction_max)$/ { printf " %s %s", $1, $2 }' "$out/$name.txt" 2> /dev/null
  echo
}

p400=options/plate_impact.opts
p3100=options/plate_impact_3100.opts
run plate400_dx0.10 -options_file $p400 -mcsph_dx 0.1e-3
run plate400_dx0.05 -options_file $p400
run plate400_dx0.05_cfl0.10 -options_file $p400 -mcsph_cfl 0.1
run plate400_dx0.05_cfl0.025 -options_file $p400 -mcsph_cfl 0.025
run plate400_long -options_file $p400 -mcsph_plate_impact_flyer_length 10e-3 -mcsph_plate_impact_target_length 20e-3 -ts_max_time 2.5e-6
run plate3100_dx0.10 -options_file $p3100 -mcsph_dx 0.1e-3
run plate3100_dx0.05 -options_file $p3100
run plate3100_dx0.05_cfl0.10 -options_file $p3100 -mcsph_cfl 0.1
run plate3100_dx0.05_cfl0.025 -options_file $p3100 -mcsph_cfl 0.025
run plate3100_dx0.05_centred -options_file $p3100 -mcsph_energy_velocity centred
run high_velocity_dx0.24 -mcsph_case high_velocity -mcsph_dx 0.24e-3
run low_velocity_dx0.25 -mcsph_case low_velocity
if [ "$what" = all ]; then
  run plate400_dx0.025 -options_file $p400 -mcsph_dx 0.025e-3 -mcsph_plate_impact_rows 32
  run plate400_dx0.0125 -options_file $p400 -mcsph_dx 0.0125e-3
  run plate400_dx0.00625 -options_file $p400 -mcsph_dx 0.00625e-3
  run plate3100_dx0.025 -options_file $p3100 -mcsph_dx 0.025e-3 -mcsph_plate_impact_rows 32
  run high_velocity -mcsph_case high_velocity
  run high_velocity_cfl0.10 -mcsph_case high_velocity -mcsph_cfl 0.1
  run high_velocity_cfl0.03 -mcsph_case high_velocity -mcsph_cfl 0.03
  run high_velocity_centred -mcsph_case high_velocity -mcsph_energy_velocity centred
  run high_velocity_dx0.18 -mcsph_case high_velocity -mcsph_dx 0.18e-3
  run high_velocity_hdx2.0 -mcsph_case high_velocity -mcsph_hdx 2.0
  run plate400_hdx2.0 -options_file $p400 -mcsph_hdx 2.0
  run low_velocity_graded0.125 -mcsph_case low_velocity -mcsph_dx 0.125e-3 -mcsph_low_velocity_graded
  run low_velocity_fine -options_file options/low_velocity_fine.opts
  run low_velocity_dx0.125 -mcsph_case low_velocity -mcsph_dx 0.125e-3
  run low_velocity_dx0.10 -mcsph_case low_velocity -mcsph_dx 0.1e-3
  run low_velocity_dx0.0833 -mcsph_case low_velocity -mcsph_dx 0.0833e-3
  run high_velocity_remedy -mcsph_case high_velocity -options_file options/strong_shock_remedy.opts
fi
