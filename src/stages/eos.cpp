// Equation-of-state step (paper section 5, final step): P = P(rho*, e) by each body's EOS (Mie-Grueneisen, Eqs.
// 30-32, linear or ideal gas; eos.hpp). Without the energy effect e is not a field and reads zero.
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StageEOS(Sim sim, PetscReal)
{
  PetscInt         n;
  Field<PetscReal> rho, e, p;
  Field<PetscInt>  body;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
  PetscCall(p.Get(sim->particles->swarm, field::p));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Material &mat = sim->bodies[body[i]].material;
    p[i]                = eos::Pressure(mat.eos, rho[i], e.Value(i));
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
