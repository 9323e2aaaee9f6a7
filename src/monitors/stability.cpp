// Stability diagnostics (docs/stability.md, "What is measured"): clumping (the smallest pair distance over the local
// spacing), numerical fracture (the fraction of particles whose neighbour count fell below a fraction, by default a
// quarter, of a full interior neighbourhood), over-compression (the largest rho/rho0), from the current positions;
// the energy error, the escaped particles and the case's plateau overshoot from the books and the case metrics.
#include <algorithm>
#include <cmath>
#include "mcsph/monitor.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/kernels/cubic_spline.hpp"

namespace mcsph {
PetscErrorCode StabilityEvaluate(Sim sim, PetscReal low_fraction, PetscInt *full_neighbours, StabilitySample *s)
{
  PetscInt              n;
  Field<PetscReal>      rho;
  Field<PetscInt>       body;
  Ghosted              &gh = sim->particles->ghost;
  std::vector<PetscInt> count;
  PetscReal             dmin2 = PETSC_MAX_REAL, rmax = 0.0, glob[2];
  PetscInt              cmax = 0, low = 0, red[2], gred[2];
  const PetscReal       hdx = sim->scheme.hdx;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  // Pairs over owned and ghost particles (halo.hpp) at the current positions; only the owned ends are counted.
  PetscCall(HaloUpdateField(sim->particles, field::x, gh.x));
  if (sim->particles->variable_h) PetscCall(HaloUpdateField(sim->particles, field::h, gh.h)); // the step changed h
  const auto &x = gh.x;
  const auto &h = gh.h;
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  count.assign(n + sim->particles->halo.ng, 0);
  const PairList &pl = sim->particles->pairs;
  for (size_t k = 0; k < pl.i.size(); k++) {
    const PetscInt  i = pl.i[k], j = pl.j[k];
    const PetscReal hij = 0.5 * (h[i] + h[j]), rc = kernel::kSupport * hij, dx = hij / hdx;
    const PetscReal r2 = Norm2(sim->particles->domain.Separation(x[i], x[j]));
    if (r2 >= rc * rc) continue;
    count[i]++;
    count[j]++;
    dmin2 = std::min(dmin2, r2 / (dx * dx));
  }
  for (PetscInt i = 0; i < n; i++) {
    cmax = std::max(cmax, count[i]);
    rmax = std::max(rmax, rho[i] / sim->bodies[body[i]].material.rho0());
  }
  PetscCallMPI(MPI_Allreduce(&cmax, &gred[0], 1, MPIU_INT, MPI_MAX, sim->comm));
  // The first evaluation (the initial lattice) fixes the full interior neighbourhood.
  if (*full_neighbours <= 0) *full_neighbours = gred[0];
  for (PetscInt i = 0; i < n; i++)
    if (count[i] < low_fraction * *full_neighbours) low++;
  PetscCall(body.Restore());
  PetscCall(rho.Restore());
  red[0] = low;
  red[1] = n;
  PetscCallMPI(MPI_Allreduce(red, gred, 2, MPIU_INT, MPI_SUM, sim->comm));
  PetscCallMPI(MPI_Allreduce(&dmin2, &glob[0], 1, MPIU_REAL, MPI_MIN, sim->comm));
  PetscCallMPI(MPI_Allreduce(&rmax, &glob[1], 1, MPIU_REAL, MPI_MAX, sim->comm));
  s->min_pair_distance_rel  = glob[0] < PETSC_MAX_REAL ? std::sqrt(glob[0]) : NAN;
  s->low_neighbour_fraction = gred[1] ? (PetscReal)gred[0] / gred[1] : 0.0;
  s->max_density_ratio      = glob[1];
  Totals tot;
  PetscCall(SimComputeTotals(sim, &tot));
  s->energy_error_rel = sim->E0 != 0.0 ? (tot.total - sim->E0) / sim->E0
                                       : NAN; // NAN: no initial energy (as the metrics)
  s->escaped          = sim->particles->escaped;
  s->overshoot_rel    = sim->metrics ? sim->metrics->PlateauOvershoot() : NAN;
  PetscFunctionReturn(0);
}

void StabilityAccumulate(StabilitySample &w, const StabilitySample &s)
{
  w.min_pair_distance_rel  = std::min(w.min_pair_distance_rel, s.min_pair_distance_rel);
  w.low_neighbour_fraction = std::max(w.low_neighbour_fraction, s.low_neighbour_fraction);
  w.max_density_ratio      = std::max(w.max_density_ratio, s.max_density_ratio);
  if (std::abs(s.energy_error_rel) > std::abs(w.energy_error_rel)) w.energy_error_rel = s.energy_error_rel;
  if (std::isfinite(s.overshoot_rel) && !(w.overshoot_rel >= s.overshoot_rel)) w.overshoot_rel = s.overshoot_rel;
  w.escaped = std::max(w.escaped, s.escaped);
}
} // namespace mcsph
