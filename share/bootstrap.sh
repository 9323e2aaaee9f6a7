#!/bin/bash
# mcsph quick start on Debian 12 as root:
#   bash share/bootstrap.sh run    install what is missing, build, run -mcsph_case high_velocity
#   bash share/bootstrap.sh test   install what is missing (ParaView and xvfb too), build, run the whole test suite,
#                                  then the sanitizer run (what .ci/run does; MCSPH_SANITIZE_RUN=0 skips the sanitizer
#                                  run)
# Extra arguments after "run" go to mcsph; MCSPH_BUILD_DIR overrides the build directory (default build/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MCSPH_BUILD_DIR:-$here/build}"
packages=(build-essential cmake pkg-config petsc-dev libhdf5-openmpi-dev openmpi-bin python3 python3-numpy python3-h5py python3-matplotlib)
# The test command also installs ParaView's Python and a virtual X server (Xvfb) for the ParaView test
# (output_paraview), and xauth, which xvfb-run calls (the way share/scripts/render_paraview.py is run on a machine
# without a display) and xvfb only recommends.
test_packages=(paraview python3-paraview xvfb xauth)

# install_missing [PACKAGE...]: the packages above and those given, the ones not installed yet.
install_missing() {
  local missing=()
  for p in "${packages[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "bootstrap: installing ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then echo "bootstrap: run as root (apt-get needs it)" >&2; exit 1; fi
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

build_mcsph() {
  mkdir -p "$build"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
  cmake --build "$build" -j "$(nproc)"
}

# The sanitizer run: a second tree built with -DMCSPH_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer),
# only mcsph and the unit tests, running the tests labelled sanitize (unit tests, one short case, the bad-input
# table). Leak detection is off: Open MPI keeps allocations alive to exit by design, and their stacks cannot be
# unwound through the system libraries, so a suppression file cannot name them; mcsph's PETSc objects are checked
# by -malloc_dump instead. UBSan halts on the first report, so any report fails the test.
sanitize_suite() {
  local sb="$build-sanitize"
  mkdir -p "$sb"
  cmake -S "$here" -B "$sb" -DCMAKE_BUILD_TYPE=Release -DMCSPH_SANITIZE=ON > "$sb/configure.log" 2>&1 || { cat "$sb/configure.log"; exit 1; }
  cmake --build "$sb" -j "$(nproc)" --target mcsph_sanitize_targets
  (cd "$sb" && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ctest --output-on-failure -j "$(nproc)" -L sanitize)
}

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
cmd="${1:-}"
shift || true
case "$cmd" in
  run)
    install_missing
    build_mcsph
    cd "$build"
    exec ./mcsph -mcsph_case high_velocity -mcsph_view_swarm hdf5:high_velocity.h5 -mcsph_view_interval 1000 -mcsph_metrics_view ascii:high_velocity_metrics.txt "$@"
    ;;
  test)
    install_missing "${test_packages[@]}"
    build_mcsph
    (cd "$build" && ctest --output-on-failure -j "$(nproc)" "$@")
    if [ "${MCSPH_SANITIZE_RUN:-1}" != 0 ]; then sanitize_suite; fi
    ;;
  *)
    echo "usage: bash share/bootstrap.sh run|test [args]" >&2
    exit 2
    ;;
esac
