// The corrected kernel gradient of Bonet & Lok (CMAME 180 (1999) 97), -mcsph_gradient_correction linear (off by
// default; the paper uses grad_i W_ij throughout). B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij is the identity in the
// bulk of a lattice, but at a free surface the kernel support is cut off and the SPH gradient of a linear field falls
// short by B. Bending stiffness lives in the outer fibres, so a plate ten particles thick is about 25% too soft
// (docs/validation/oscillating_plate.md). With B_i^-T grad_i W_ij in each particle's own sums every gradient of a
// linear field is exact. The pairwise forces take each particle's gradient with its own stress, so they stay
// antisymmetric (linear momentum exact) and each particle books the work of its own stress (pair_terms.hpp).
#include "mcsph/stages.hpp"
#include "mcsph/halo.hpp"
#include "mcsph/log.hpp"
#include "mcsph/stages/pair_terms.hpp"

namespace mcsph {
PetscErrorCode PairGeometryCorrect(Sim sim, const Vec2 *x, PairGeometry &g)
{
  const Ghosted &gh = sim->particles
                        ->ghost; // m and rho at the start of the step of owned and ghost particles (halo.hpp)
  const PairGeometry &pairs = sim->particles->geom_n; // the interacting pairs (both geometries share them)
  std::vector<Grad2> &Binv  = sim->scratch.step.Binv;
  const PetscReal det_min   = 0.1; // InverseOrIdentity: B keeps at least about a third of the bulk's in each direction

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_GradientCorrection, 0, 0, 0, 0));
  const PetscInt n = sim->particles->halo.n, nx = n + sim->particles->halo.ng;
  Binv.resize(nx);
  std::fill(Binv.begin(), Binv.begin() + nx, Grad2{0.0, 0.0, 0.0, 0.0});
  for (size_t k = 0; k < pairs.i.size(); k++) {
    const PetscInt i = pairs.i[k], j = pairs.j[k];
    const Vec2     xji = -1.0 * sim->particles->domain.Separation(x[i], x[j]); // x_j - x_i (minimum image)
    pair::AddGradient(Binv[i], gh.m[j] / gh.rho[j], xji, g.gradW[k]);
    pair::AddGradient(Binv[j], gh.m[i] / gh.rho[i], xji, g.gradW[k]);
  }
  // An owned particle's B is complete (all its pairs are in the list); a ghost's comes from its owner.
  for (PetscInt i = 0; i < n; i++) Binv[i] = pair::InverseOrIdentity(Binv[i], det_min);
  PetscCall(HaloUpdateArray(sim->particles->halo, Binv));
  ResizeDiscard(g.gradWj, g.gradW.size());
  for (size_t k = 0; k < pairs.i.size(); k++) {
    const Vec2 raw = g.gradW[k];
    g.gradW[k]     = pair::CorrectGradient(Binv[pairs.i[k]], raw);
    g.gradWj[k]    = pair::CorrectGradient(Binv[pairs.j[k]], raw);
  }
  PetscCall(PetscLogEventEnd(MCSPH_GradientCorrection, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
