// Artificial viscosity (Monaghan & Gingold 1983; Monaghan 1992, Eq. 4.1), a remedy outside MCSPH for strong shocks
// (README "Numerical stability"). Off by default (-mcsph_artificial_viscosity 0). When on, it runs after the
// pressure correction (Eq. 25.1-25.2) and before the positions (Eq. 25.3): v(t) -= dt sum_j m_j Pi_ij grad_i W_ij,
// pairwise antisymmetric (momentum exact), and the viscous heating e_i += dt/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
// (Monaghan 1992, Eq. 4.4), so the energy it takes from the motion goes into internal energy.
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"
#include "mcsph/stages/remedies.hpp"

namespace mcsph {
PetscErrorCode StageArtificialViscosity(Sim sim, PetscReal dt)
{
  PetscInt                n;
  Field<Vec2>             x, v;
  Field<PetscReal>        m, rho, e, h;
  Field<PetscInt>         body;
  std::vector<Vec2>      &acc = sim->scratch.acc;
  std::vector<PetscReal> &c = sim->scratch.vol, &heat = sim->scratch.dedt;
  const PairGeometry     &g     = sim->geom_n;
  const PetscReal         alpha = sim->scheme.av_alpha, beta = sim->scheme.av_beta;

  PetscFunctionBeginUser;
  if (alpha <= 0.0 && beta <= 0.0) PetscFunctionReturn(0);
  PetscCall(PetscLogEventBegin(MCSPH_ArtificialViscosity, 0, 0, 0, 0));
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(e.Get(sim->swarm, field::e));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(body.Get(sim->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Material &mat = sim->bodies[body[i]].material;
    c[i]                = std::sqrt(std::max(eos::SoundSpeed2(mat.mg, mat.a, rho[i], e[i]), 0.01 * mat.mg.c0 * mat.mg.c0));
  }
  std::fill(acc.begin(), acc.begin() + n, Vec2{0.0, 0.0});
  std::fill(heat.begin(), heat.begin() + n, 0.0);
  for (size_t k = 0; k < g.i.size(); k++) {
    const PetscInt  i = g.i[k], j = g.j[k];
    const Vec2      xij = sim->domain.Separation(x[i], x[j]), vij = v[i] - v[j];
    const PetscReal Pi = pair::ArtificialViscosity(xij, vij, 0.5 * (h[i] + h[j]), 0.5 * (c[i] + c[j]), 0.5 * (rho[i] + rho[j]), alpha, beta);
    if (Pi == 0.0) continue;
    const PetscReal w = 0.5 * Pi * Dot(vij, g.gradW[k]);
    acc[i]            = acc[i] - (m[j] * Pi) * g.gradW[k];
    acc[j]            = acc[j] + (m[i] * Pi) * g.gradW[k];
    heat[i] += m[j] * w;
    heat[j] += m[i] * w;
  }
  for (PetscInt i = 0; i < n; i++) {
    v[i] = v[i] + dt * acc[i];
    e[i] += dt * heat[i];
  }
  PetscCall(body.Restore());
  PetscCall(h.Restore());
  PetscCall(e.Restore());
  PetscCall(rho.Restore());
  PetscCall(m.Restore());
  PetscCall(v.Restore());
  PetscCall(x.Restore());
  PetscCall(PetscLogEventEnd(MCSPH_ArtificialViscosity, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
