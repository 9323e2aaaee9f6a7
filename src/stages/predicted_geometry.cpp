// Temporary positions of paper Eq. 23.3, r* = r + v** dt, and the kernel gradients on r* that the continuity step
// (Eq. 24) and the pressure correction (Eq. 25.1) use. Left out of the pipeline by -mcsph_predicted_geometry 0.
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode StagePredictedGeometry(Sim sim, PetscReal dt)
{
  PetscInt         n;
  Field<Vec2>      x, vs, xs;
  Field<PetscReal> h;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_Geometry, 0, 0, 0, 0));
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(vs.Get(sim->swarm, field::v_star));
  PetscCall(xs.Get(sim->swarm, field::x_star));
  PetscCall(h.Get(sim->swarm, field::h));
  for (PetscInt i = 0; i < n; i++) xs[i] = x[i] + dt * vs[i];
  // r* is one step's motion from r(t - dt): the pairs interacting there are those of r(t - dt) up to pairs entering
  // the support within the step, whose kernel gradient is negligible (PairGeometryUpdate).
  PetscCall(PairGeometryUpdate(sim->domain, sim->geom_n, xs.data, h.data, sim->geom_star));
  PetscCall(h.Restore());
  PetscCall(xs.Restore());
  PetscCall(vs.Restore());
  PetscCall(x.Restore());
  PetscCall(PetscLogEventEnd(MCSPH_Geometry, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
