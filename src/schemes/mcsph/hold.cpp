// Boundary holds (the Hold effect): particles of a held body keep the body's velocity v0 (fixed when v0 = 0). The
// pipeline applies it to v** before r* and the continuity step, and to v(t) before the position update, so a held
// particle moves at v0 while its density, pressure and stress evolve with its neighbours (a dynamic boundary).
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
// Held bodies take their prescribed velocity twice a step: v** after the deviatoric step (Eq. 23.2), so that r* and
// the continuity step see it, and v(t) after the pressure correction (Eq. 25.2). Each writes one field.
static PetscErrorCode HoldField(Sim sim, const char *fname)
{
  PetscInt        n;
  Field<Vec2>     v;
  Field<PetscInt> body;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(v.Get(sim->particles->swarm, fname));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Body &b = sim->bodies[body[i]];
    if (b.hold) v[i] = b.v0;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode StageHoldStar(Sim sim, PetscReal)
{
  PetscFunctionBeginUser;
  PetscCall(HoldField(sim, field::v_star));
  PetscFunctionReturn(0);
}

PetscErrorCode StageHoldNew(Sim sim, PetscReal)
{
  PetscFunctionBeginUser;
  PetscCall(HoldField(sim, field::v));
  PetscFunctionReturn(0);
}
} // namespace mcsph
