// Body-force step, paper Eq. 22: v* = v(t - dt) + g dt. "Ignorable" in impact (section 5) but kept as its own stage.
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StageBodyForce(Sim sim, PetscReal dt)
{
  PetscInt    n;
  Field<Vec2> v, vs;
  const Vec2  g = sim->scheme.g;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(vs.Get(sim->particles->swarm, field::v_star));
  for (PetscInt i = 0; i < n; i++) vs[i] = v[i] + dt * g;
  PetscFunctionReturn(0);
}
} // namespace mcsph
