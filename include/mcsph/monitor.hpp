#pragma once
// Monitors and measurements: the conservation and gauge monitors (-mcsph_monitor_*), the case metrics reported at
// the end of a run (-mcsph_metrics_view) and their optional checks against stated bounds (-mcsph_metrics_expect).
#include <cmath>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include "mcsph/sim.hpp"

namespace mcsph {
struct Scene;
typedef std::vector<std::pair<std::string, PetscReal>> MetricList;

// Run state of the monitors and metrics that a restart carries on (src/io/checkpoint.cpp stores it): named arrays,
// the same on every rank (every measurement is a reduction over all ranks).
typedef std::vector<std::pair<std::string, std::vector<PetscReal>>> StateList;
// The entry called name, which must hold n values (n < 0: any number); a missing entry is an error.
PetscErrorCode StateGet(MPI_Comm comm, const StateList &in, const char name[], PetscInt n, std::vector<PetscReal> &v);
// The entry `name` of exactly dst.size() scalars, read into *dst[0], *dst[1], ... (the Save side lists them in order).
PetscErrorCode StateGetScalars(MPI_Comm comm, const StateList &in, const char name[],
                               std::initializer_list<PetscReal *> dst);

// Case-specific measurements, observed after every step and reported at the end.
struct Metrics {
  virtual ~Metrics()                                                               = default;
  virtual PetscErrorCode             Observe(Sim sim, PetscReal t)                 = 0;
  virtual PetscErrorCode             Report(Sim sim, PetscReal t, MetricList &out) = 0;
  // What Observe has accumulated (extremes, samples), so that a restarted run reports what one run would.
  virtual PetscErrorCode             Save(StateList &out) const                    = 0;
  virtual PetscErrorCode             Load(MPI_Comm comm, const StateList &in)      = 0;
  // Overshoot of the stress behind the front over the post-shock plateau, (peak - plateau)/plateau, for a case with
  // a plateau (plate_impact), from the last observed state; NaN otherwise or before a plateau has formed.
  [[nodiscard]] virtual PetscReal    PlateauOvershoot() const { return NAN; }
  // A metric Report gives as NaN could not be measured in this run: the metrics table prints it as "n/a" with the
  // reason given here for its name (Report fills it), or a general one.
  std::map<std::string, std::string> not_measured;
};
PetscErrorCode MetricsCreate(Sim sim, const Scene &scene, Metrics **m);
PetscErrorCode MetricsDestroy(Metrics **m);

// SPH (Shepard-normalised) interpolation of p, rho, v_x and sigma_xx at a point, over particles of one body
// (body < 0: all bodies). Collective.
struct PointSample {
  PetscReal p, rho, vx, vy, sxx, weight;
};
PetscErrorCode SampleAtPoint(Sim sim, Vec2 x, PetscInt body, PointSample *s);

// Stability diagnostics of the current state (docs/stability.md, "What is measured"): smallest pair distance over
// the local spacing dx_ij = h_ij / hdx (clumping), fraction of particles with fewer than low_fraction * full_neighbours
// interacting neighbours (numerical fracture; full_neighbours <= 0 is set from this call, the initial lattice),
// largest rho/rho0 (over-compression), the energy error (E - E0)/E0, the particles that left the domain, and the
// overshoot of sigma_xx behind the front over its post-shock plateau where the case has one (else NaN).
// Collective.
struct StabilitySample {
  PetscReal min_pair_distance_rel, low_neighbour_fraction, max_density_ratio, energy_error_rel, overshoot_rel;
  PetscInt  escaped;
};
PetscErrorCode StabilityEvaluate(Sim sim, PetscReal low_fraction, PetscInt *full_neighbours, StabilitySample *s);
// Folds s into the run's extremes: smallest pair distance, largest fraction, ratio, overshoot and escaped count, and
// the energy error of largest magnitude (signed). A NaN overshoot (no plateau yet) leaves the extreme unchanged.
void           StabilityAccumulate(StabilitySample &worst, const StabilitySample &s);
[[nodiscard]] inline StabilitySample StabilityWorstInit()
{
  return {PETSC_MAX_REAL, 0.0, 0.0, 0.0, NAN, 0};
}

PetscErrorCode MonitorsSetFromOptions(Sim sim, TS ts);
// -mcsph_monitor_progress: a line on rank 0 every few seconds of wall time (src/monitors/progress.cpp).
PetscErrorCode ProgressMonitorSetFromOptions(Sim sim, TS ts);
// setup: seconds from start-up to the solve; solve, solve_cpu: wall and CPU seconds in TSSolve, of which the monitors
// and output (timed in the monitor) are reported apart, so that wall_s and cpu_s are the time stepping alone.
PetscErrorCode MetricsFinish(Sim sim, TS ts, PetscReal setup, PetscReal solve, PetscReal solve_cpu);
// CPU seconds of this process (std::clock; Debian's PetscGetCPUTime does not count them).
PetscLogDouble CPUSeconds();
PetscErrorCode MonitorsDestroy(Sim sim, PetscBool complete);
// The monitors' run state (stability extremes, the reference neighbour count, gauge positions, the last observed
// time) and the case metrics' state, for a checkpoint and a restart.
PetscErrorCode MonitorsSaveState(Sim sim, StateList &out);
PetscErrorCode MonitorsLoadState(Sim sim, const StateList &in);
} // namespace mcsph
