// Smoothing length that follows the density (-mcsph_smoothing_length density; sim.hpp SmoothingLength):
// h_i = hdx (m_i / rho_i)^(1/2) in 2D after the step's density update, so that h stays hdx times the local particle
// spacing (Monaghan 1992 section 3.1; Monaghan 2005 section 2.5). For a particle at its initial density this is
// its initial h = hdx dx, with m = rho0 dx^2.
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StageSmoothingLength(Sim sim, PetscReal)
{
  PetscInt         n;
  Field<PetscReal> m, rho, h;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(m.Get(sim->particles->swarm, field::m));
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(h.Get(sim->particles->swarm, field::h));
  for (PetscInt i = 0; i < n; i++) h[i] = sim->scheme.hdx * std::sqrt(m[i] / rho[i]);
  PetscFunctionReturn(0);
}
} // namespace mcsph
