// Artificial stress (Monaghan 2000; Gray, Monaghan & Swift 2001), a remedy for the tensile instability that plain
// MCSPH does not have (README "Numerical stability"). Off by default (-mcsph_artificial_stress 0). When on, it runs
// between the body force (Eq. 22) and the deviatoric step (Eq. 23) and adds its acceleration to v*, from the stress
// state and the geometry at the start of the step; pairwise antisymmetric, so linear momentum stays exact. Its work
// goes into the energy equation as in Monaghan (2000), Eq. 4.12: de_i += dt/2 sum_j m_j (v_j - v_i) . b_ij with
// b_ij = f_ij^n (R_i + R_j) . grad_i W_ij (the form of Eq. 16), so the term cannot pump kinetic energy into the
// run (without it a run at 6 km/s gained 95 times its energy within 50 steps at 7 us).
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"
#include "mcsph/stages/remedies.hpp"
#include "mcsph/stages/pair_terms.hpp"

namespace mcsph {
PetscErrorCode StageArtificialStress(Sim sim, PetscReal dt)
{
  PetscInt                n;
  Field<Vec2>             x, vs;
  Field<PetscReal>        m, rho, p, h, e;
  Field<Stress>           S;
  std::vector<Vec2>      &acc  = sim->scratch.acc;
  std::vector<Stress>    &R    = sim->scratch.R;
  std::vector<PetscReal> &dedt = sim->scratch.dedt;
  const PairGeometry     &g    = sim->geom_n;
  const PetscReal         eps = sim->scheme.artificial_stress, nexp = sim->scheme.artificial_stress_n, hdx = sim->scheme.hdx;

  PetscFunctionBeginUser;
  if (eps <= 0.0) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(MCSPH_ArtificialStress, 0, 0, 0, 0));
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(vs.Get(sim->swarm, field::v_star));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(p.Get(sim->swarm, field::p));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(S.Get(sim->swarm, field::S));
  PetscCall(e.Get(sim->swarm, field::e));
  for (PetscInt i = 0; i < n; i++) R[i] = pair::ArtificialStress(S[i], p[i], rho[i], eps);
  std::fill(acc.begin(), acc.begin() + n, Vec2{0.0, 0.0});
  std::fill(dedt.begin(), dedt.begin() + n, 0.0);
  for (size_t k = 0; k < g.i.size(); k++) {
    const PetscInt i = g.i[k], j = g.j[k];
    const Stress  &Ri = R[i], &Rj = R[j];
    if (Ri.xx == 0.0 && Ri.xy == 0.0 && Ri.yy == 0.0 && Rj.xx == 0.0 && Rj.xy == 0.0 && Rj.yy == 0.0) continue;
    const PetscReal hij = 0.5 * (h[i] + h[j]), r = std::sqrt(Norm2(sim->domain.Separation(x[i], x[j])));
    const PetscReal f = pair::ArtificialStressFactor(KernelW(sim->scheme.kernel, r, hij), KernelW(sim->scheme.kernel, hij / hdx, hij), nexp);
    const Vec2      b = f * pair::StressBracket(Ri, Rj, g.gradW[k]);
    const PetscReal w = pair::EnergyTerm(vs[i], vs[j], b);
    acc[i]            = acc[i] + m[j] * b;
    acc[j]            = acc[j] - m[i] * b;
    dedt[i] += m[j] * w;
    dedt[j] += m[i] * w;
  }
  for (PetscInt i = 0; i < n; i++) {
    vs[i] = vs[i] + dt * acc[i];
    e[i] += dt * dedt[i];
  }
  PetscCall(e.Restore());
  PetscCall(S.Restore());
  PetscCall(h.Restore());
  PetscCall(p.Restore());
  PetscCall(rho.Restore());
  PetscCall(m.Restore());
  PetscCall(vs.Restore());
  PetscCall(x.Restore());
  PetscCall(PetscLogEventEnd(MCSPH_ArtificialStress, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
