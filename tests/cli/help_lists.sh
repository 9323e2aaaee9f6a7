#!/bin/sh
# help_lists.sh EXE: -help documents every option class a user needs (scheme, case, body constants, monitors,
# output, strictness): each name below must appear as an option line of the help text.
exe="$1"
help="$("$exe" -help -mcsph_case low_velocity -ts_max_steps 0 2>&1)" || { echo "$help"; exit 1; }
missing=""
for o in case cfl hdx skin dx velocity gap yield_limiter energy_velocity eos_gruneisen predicted_geometry plane_strain_szz \
  projectile_material projectile_eos projectile_strength target_eos projectile_rho0 projectile_c0 projectile_s projectile_gamma projectile_mu projectile_Y0 target_material target_mu \
  low_velocity_graded low_velocity_fine_depth monitor_conservation monitor_gauges monitor_interval view_swarm view_interval \
  metrics_expect material_file strict gravity monitor_stability stability_interval kernel stability_neighbour_fraction \
  stability_max_energy_error scheme av_alpha av_beta av_eta av_switch av_alpha_min av_alpha_max av_decay artificial_stress artificial_stress_n xsph density_update jaumann_velocity gradient_correction; do
  printf '%s\n' "$help" | grep -q -- "^ *-mcsph_$o[ :]" || missing="$missing -mcsph_$o"
done
[ -z "$missing" ] && { echo "all documented"; exit 0; }
echo "-help does not document:$missing"
exit 1
