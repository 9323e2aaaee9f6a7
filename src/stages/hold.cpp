// Boundary holds (the Hold effect): particles of a held body keep the body's velocity v0 (fixed when v0 = 0). The
// pipeline applies it to v** before r* and the continuity step, and to v(t) before the position update, so a held
// particle moves at v0 while its density, pressure and stress evolve with its neighbours (a dynamic boundary).
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StageHold(Sim sim, PetscReal)
{
  PetscInt        n;
  Field<Vec2>     vs, v;
  Field<PetscInt> body;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_Hold, 0, 0, 0, 0));
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(vs.Get(sim->particles->swarm, field::v_star));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Body &b = sim->bodies[body[i]];
    if (b.hold) vs[i] = v[i] = b.v0;
  }
  PetscCall(PetscLogEventEnd(MCSPH_Hold, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
