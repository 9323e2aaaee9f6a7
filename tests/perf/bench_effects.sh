#!/bin/bash
# Benchmark (not a test: it never fails on a time): what each effect of the pipeline costs. One scene, the planar
# Al-Al impact (options/plate_impact.opts, 5,760 particles, the first 800 steps), run with the full pipeline and
# with one effect less each time (by changing what the scene calls for: an elastic solid has no plasticity, a fluid
# no strength, a linear EOS without a Grueneisen term no energy equation), and once with the body force forced on
# (g = 0). Reports time per step, its ratio to the full pipeline, and the stage events that ran.
#   bash tests/perf/bench_effects.sh [BUILD_DIR] [extra mcsph options]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
shift || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

variants=(
  "full (strength, plasticity, energy)|"
  "no plasticity (elastic)|-mcsph_projectile_strength elastic -mcsph_target_strength elastic"
  "no strength (fluid)|-mcsph_projectile_strength none -mcsph_target_strength none"
  "no energy equation (linear EOS)|-mcsph_projectile_eos linear -mcsph_target_eos linear -mcsph_projectile_gamma 0 -mcsph_target_gamma 0"
  "+ body force forced on (g = 0)|-mcsph_effect_body_force on"
)
printf "%-40s %12s %8s  %s\n" "pipeline" "ms/step" "ratio" "stages run (event: s)"
base=""
for v in "${variants[@]}"; do
  name="${v%%|*}"
  opts="${v#*|}"
  # shellcheck disable=SC2086
  "$build/mcsph" -options_file "$here/options/plate_impact.opts" -ts_max_steps 800 -mcsph_metrics_view ascii:"$out/m.txt" -log_view ascii:"$out/log.txt" $opts "$@" > "$out/run.log"
  wall=$(awk '$1 == "wall_s" { print $2 }' "$out/m.txt")
  steps=$(awk '$1 == "steps" { print $2 }' "$out/m.txt")
  ms=$(awk -v w="$wall" -v s="$steps" 'BEGIN { printf "%.3f", 1e3 * w / s }')
  [ -n "$base" ] || base="$ms"
  stages=$(awk '/^MCSPH(BodyForce|Deviatoric|Continuity|EOS|PressCorr|Position|Energy|Jaumann|Plasticity|Hold) / { printf "%s:%.2f ", substr($1, 6), $4 }' "$out/log.txt")
  printf "%-40s %12s %8.3f  %s\n" "$name" "$ms" "$(awk -v a="$ms" -v b="$base" 'BEGIN { print a / b }')" "$stages"
done
