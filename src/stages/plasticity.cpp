// von Mises limit, paper Eqs. 33-35: S -> f S with f from -mcsph_yield_limiter (radial_return by default,
// paper_eq34 for the literal Eq. 34); J2 includes S_zz (plane strain). Only elastic_plastic bodies are limited.
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StagePlasticity(Sim sim, PetscReal)
{
  PetscInt        n;
  Field<Stress>   S;
  Field<PetscInt> body;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(S.Get(sim->particles->swarm, field::S));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Material &mat = sim->bodies[body[i]].material;
    if (mat.HasPlasticity()) S[i] = strength::Scale(S[i], strength::YieldFactor(S[i], mat.Y0, sim->scheme.limiter));
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
