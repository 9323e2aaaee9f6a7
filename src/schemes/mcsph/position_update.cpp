// Trapezoidal position update, paper Eq. 25.3: r(t) = r(t - dt) + dt/2 (v(t) + v(t - dt)); rho = rho* (Eq. 25.4)
// is already in place.
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StagePositionUpdate(Sim sim, PetscReal dt)
{
  PetscInt    n;
  Field<Vec2> x, v, vp;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(x.Get(sim->particles->swarm, field::x));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(vp.Get(sim->particles->swarm, field::v_prev));
  for (PetscInt i = 0; i < n; i++) x[i] = sim->scratch.step.xstart[i] + (0.5 * dt) * (v[i] + vp[i]);
  PetscFunctionReturn(0);
}
} // namespace mcsph
