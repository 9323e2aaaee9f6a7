// MCSPH-R's stages (-mcsph_scheme mcsph_r): the paper's continuity (Eq. 24) and pressure correction (Eqs. 25.1-25.2)
// with the pair values of the split taken from one Riemann problem on each pair's axis (riemann_terms.hpp), the
// problem of the pressure alone (the deviatoric stress has acted in Eq. 23.2): on the axis a particle's state is
// u = v** . e and P = p, with impedance rho c. Continuity takes the contact's normal velocity U* (with the pressure
// of the last step), the pressure correction its normal pressure P* (with p(rho*, e) of the EOS step):
//   div v**_i = sum_j 2 (m_j/rho_j) (U*_ij - u_i) |grad_i W_ij|,
//   dv_i      = -dt sum_j 2 m_j P*_ij/(rho_i rho_j) grad_i W_ij.
// With U* and P* the pair means these are the paper's sums; the difference is the upwind dissipation of the Riemann
// problem, Z (u_L - u_R)/2 in P* (none where the reconstructed states agree), in place of an artificial viscosity.
// The energy stage books the pressure work pair by pair with the same bracket (Scratch::step.press_b). Axisymmetric
// geometry: the meridian areas and the hoop rate of v** in continuity; in the correction the pair bracket per 2 pi r
// as the standard form has it, (1/(2 pi r_i) + 1/(2 pi r_j))/2 in place of 1, and the pressure part p_i s_i /
// (rho_i r_i) e_r of the hoop force, all on r* as StagePressureCorrection.
#include <algorithm>
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/stages/pair_terms.hpp"
#include "mcsph/stages/riemann_terms.hpp"
#include "mcsph/stages/axisymmetric.hpp"

namespace mcsph {
namespace {
// The pair's axis states from v and the pressure, reconstructed to the contact when asked (Scratch::contact holds
// the slopes of v and of sigma = -p I).
struct AxisPair {
  pair::AxisState L, R;
  Vec2            e;
  PetscReal       g;
};

bool AxisOf(Sim sim, size_t k, const PairGeometry &g, const std::vector<Vec2> &v, bool recon, AxisPair &a)
{
  const Ghosted &gh = sim->particles->ghost;
  const auto    &c  = sim->scratch.contact;
  const PetscInt i = sim->particles->geom_n.i[k], j = sim->particles->geom_n.j[k]; // the pairs both geometries share
  a.g = std::sqrt(Norm2(g.gradW[k]));
  if (a.g == 0.0) return false; // beyond the support (a pair of the skin)
  a.e = (1.0 / a.g) * g.gradW[k];
  a.L = {Dot(v[i], a.e), gh.p[i], c.Z[i]};
  a.R = {Dot(v[j], a.e), gh.p[j], c.Z[j]};
  if (recon) {
    const auto     &x = sim->scheme.predicted_geometry ? gh.x_star : gh.x; // the positions of the geometry
    const PetscReal r = std::sqrt(Norm2(sim->particles->domain.Separation(x[i], x[j])));
    pair::ReconstructAxisVelocity(a.L, a.R, pair::AxisSlope(c.slope[i], a.e), pair::AxisSlope(c.slope[j], a.e), r);
    pair::Reconstruct(a.L.P, a.R.P, pair::AxisPressureSlope({c.dsxx[i], c.dsxy[i], c.dsyy[i]}, a.e),
                      pair::AxisPressureSlope({c.dsxx[j], c.dsxy[j], c.dsyy[j]}, a.e), r);
  }
  return true;
}

const PairGeometry &SplitGeometry(Sim sim)
{
  return sim->scheme.predicted_geometry ? sim->particles->geom_star : sim->particles->geom_n;
}

// The impedances, the slopes (when reconstructing) and then every pair's axis states and contact, handed to
// fn(k, i, j, axis, contact): the part both stages share.
template <class Fn>
PetscErrorCode ForEachContact(Sim sim, PetscInt nx, Fn fn)
{
  const PairGeometry &g     = SplitGeometry(sim);
  const PairGeometry &pairs = sim->particles->geom_n; // the interacting pairs (both geometries share them)
  const bool          recon = sim->scheme.contact_reconstruction == ContactReconstruction::Linear;
  PetscFunctionBeginUser;
  ContactImpedance(sim, nx);
  const auto &x = sim->scheme.predicted_geometry ? sim->particles->ghost.x_star : sim->particles->ghost.x; // of g
  if (recon) PetscCall(ContactSlopes(sim, pairs, g, x, sim->particles->ghost.v_star, false));
  for (size_t k = 0; k < pairs.i.size(); k++) {
    AxisPair a;
    if (!AxisOf(sim, k, g, sim->particles->ghost.v_star, recon, a)) continue;
    fn(k, pairs.i[k], pairs.j[k], a, pair::AcousticRiemann(a.L, a.R));
  }
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode StageRiemannContinuity(Sim sim, PetscReal dt)
{
  PetscInt                n;
  Field<PetscReal>        rho;
  const Ghosted          &gh   = sim->particles->ghost; // v**, m, rho(t - dt), p, e and body of owned and ghost
  std::vector<PetscReal> &divv = sim->scratch.step.divv;
  std::vector<PetscReal> &V    = sim->scratch.continuity.vol;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  const PetscInt nx = n + sim->particles->halo.ng;
  V.resize(nx);
  divv.assign(nx, 0.0);
  const bool axisymmetric = sim->scheme.geometry == Geometry::Axisymmetric;
  AxisymmetricVolumes(sim, SplitStarPositions(sim), nx, V); // m / rho in plane strain
  PetscCall(
    ForEachContact(sim, nx, [&](size_t, PetscInt i, PetscInt j, const AxisPair &a, const pair::ContactState &c) {
      const PetscReal ui = Dot(gh.v_star[i], a.e), uj = Dot(gh.v_star[j], a.e);
      divv[i] += 2.0 * V[j] * (c.u - ui) * a.g;
      divv[j] += 2.0 * V[i] * (uj - c.u) * a.g;
    }));
  if (axisymmetric) {
    std::vector<PetscReal> hoop;
    PetscCall(AxisymmetricHoopRate(sim, sim->particles->geom_n, SplitStarPositions(sim), gh.v_star.data(), V, hoop));
    for (PetscInt i = 0; i < n; i++) divv[i] += hoop[i];
  }
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  if (sim->scheme.density_form == DensityForm::Summation) { // rho* the kernel sum on r* (sim.hpp DensityForm)
    std::vector<PetscReal> &sum = sim->scratch.continuity.rho_sum;
    PetscCall(DensitySummation(sim, SplitStarPositions(sim), sum));
    for (PetscInt i = 0; i < n; i++) rho[i] = sum[i];
    PetscFunctionReturn(0);
  }
  for (PetscInt i = 0; i < n; i++) rho[i] -= rho[i] * divv[i] * dt;
  PetscFunctionReturn(0);
}

PetscErrorCode StageRiemannPressureCorrection(Sim sim, PetscReal dt)
{
  PetscInt           n;
  Field<Vec2>        v, vs;
  const Ghosted     &gh  = sim->particles->ghost; // v**, m, rho*, p, e and body of owned and ghost particles
  const auto        &G   = SplitGeometry(sim).gradW;
  std::vector<Vec2> &acc = sim->scratch.pressure_correction.acc;
  std::vector<Vec2> &pb  = sim->scratch.step.press_b;
  auto              &pr  = sim->scratch.step.pr;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  const PetscInt nx = n + sim->particles->halo.ng;
  acc.assign(nx, Vec2{0.0, 0.0});
  ResizeDiscard(pb, sim->particles->geom_n.i.size());
  std::fill(pb.begin(), pb.end(), Vec2{0.0, 0.0});
  pr.resize(nx);
  for (PetscInt i = 0; i < nx; i++) pr[i] = gh.p[i] / (gh.rho[i] * gh.rho[i]); // for the monitors that read it
  const bool             axisymmetric = sim->scheme.geometry == Geometry::Axisymmetric;
  const Vec2            *x            = SplitStarPositions(sim);
  std::vector<PetscReal> inv_ring;
  if (axisymmetric) {
    inv_ring.resize(nx);
    for (PetscInt i = 0; i < nx; i++) inv_ring[i] = 1.0 / SimRingFactor(sim, x[i]);
  }
  PetscCall(
    ForEachContact(sim, nx, [&](size_t k, PetscInt i, PetscInt j, const AxisPair &, const pair::ContactState &c) {
      const PetscReal P = axisymmetric ? c.P * (0.5 * (inv_ring[i] + inv_ring[j])) : c.P;
      const Vec2      b = (-2.0 * P / (gh.rho[i] * gh.rho[j])) * G[k]; // a_i += m_j b, a_j -= m_i b
      pb[k]             = b;
      acc[i]            = acc[i] + gh.m[j] * b;
      acc[j]            = acc[j] - gh.m[i] * b;
    }));
  if (axisymmetric) PetscCall(SplitPressureHoopForce(sim, acc));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(vs.Get(sim->particles->swarm, field::v_star));
  for (PetscInt i = 0; i < n; i++) v[i] = vs[i] + dt * acc[i];
  PetscFunctionReturn(0);
}
} // namespace mcsph
