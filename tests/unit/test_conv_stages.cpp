// Checks each pair stage of the conventional scheme (src/schemes/conventional/stages.cpp) against a brute-force
// O(N^2) reference, on one rank and without a case, in the manner of test_stages.cpp: a Sim is put together by hand
// (two bodies of share/materials.dat, aluminium with strength and copper as a fluid, the conventional scheme's ops)
// over a particle layer filled directly with a jittered lattice (no two particles coincide; h varying by +-10 % so
// that h_ij = (h_i + h_j)/2 matters; periodic in y, so that pairs across the periodic edge take the minimum image).
// The fields are random within physical ranges; p comes from StageEOS (EOS first, as the scheme's stage list runs
// it), with rho within +-2 % of rho0 so that both compression and tension occur.
//
// The stages accumulate into sim->scratch.conv (and scratch.step.av_phimax) on the pair geometry that
// StageConvGeometry points sim->scratch.conv.geom at (pass 0: geom_n); the scratch arrays are sized to n as
// ConventionalStep sizes them. Each rate stage is run on its own (acc and dedt zeroed before the artificial
// viscosity and artificial stress, which add to them) and its output compared with the same quantity summed over
// ALL ordered pairs (i, j != i) with |x_ij| < 2 h_ij, the kernel gradient dW/dr(r, h_ij) x_ij / r and W taken from
// include/mcsph/kernels/ directly: the reference never sees the pair list, the cell list or the pair geometry. The
// pure per-pair functions of conventional_terms.hpp (phi_ij, Pi_ij, the artificial-stress tensor and weight) and the
// EOS sound speed are reused; they have their own tests (test_conventional, test_remedies, test_eos).
//
// Tolerance: |stage - reference| <= 1e-12 max |reference| over every component of the checked array. The reference
// adds the same terms in another order (i's sum over all j instead of the half list's i-j pairs, and the stage's
// own factorisations such as (S/rho^2 precomputed), so the two differ by a few ulps times the number of neighbours
// (about 30): some 1e-15 relative. A missing pair, a wrong sign or a missing factor changes some particle's rate by
// about 1/30 of its size, far above the tolerance. With -drop_pair one interacting pair (both ends in the strength
// body, approaching, at least one end in tension) is removed from the pair geometry after StageConvGeometry has
// computed it, as a broken pair loop would miss it: every pair-sum verdict must then turn to "no" (av_phimax, a
// maximum over neighbours, may keep its value when the dropped pair is not the largest |phi_ij| of either end).
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>
#include <petscsys.h>
#include "mcsph/eos.hpp"
#include "mcsph/kernels/kernel.hpp"
#include "mcsph/material.hpp"
#include "mcsph/particles.hpp"
#include "mcsph/scheme.hpp"
#include "mcsph/sim.hpp"
#include "mcsph/stages.hpp"
#include "mcsph/stages/conventional_terms.hpp"
#include "mcsph/swarm.hpp"

using namespace mcsph;

namespace {
struct Cloud {
  std::vector<Vec2>      x, v;
  std::vector<PetscReal> m, rho, p, e, h;
  std::vector<Stress>    S;
  std::vector<PetscInt>  body;
  PetscInt               n = 0;
};

PetscErrorCode ReadCloud(Sim sim, Cloud &c)
{
  DM               swarm = sim->particles->swarm;
  Field<Vec2>      x, v;
  Field<PetscReal> m, rho, p, e, h;
  Field<Stress>    S;
  Field<PetscInt>  body;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &c.n));
  PetscCall(x.Get(swarm, field::x));
  PetscCall(v.Get(swarm, field::v));
  PetscCall(m.Get(swarm, field::m));
  PetscCall(rho.Get(swarm, field::rho));
  PetscCall(p.Get(swarm, field::p));
  PetscCall(e.Get(swarm, field::e));
  PetscCall(h.Get(swarm, field::h));
  PetscCall(S.Get(swarm, field::S));
  PetscCall(body.Get(swarm, field::body));
  const PetscInt n = c.n;
  c.x.assign(x.data, x.data + n);
  c.v.assign(v.data, v.data + n);
  c.m.assign(m.data, m.data + n);
  c.rho.assign(rho.data, rho.data + n);
  c.p.assign(p.data, p.data + n);
  c.e.assign(e.data, e.data + n);
  c.h.assign(h.data, h.data + n);
  c.S.assign(S.data, S.data + n);
  c.body.assign(body.data, body.data + n);
  PetscFunctionReturn(0);
}

// The brute-force pair loop: every ordered pair (i, j != i) with |x_ij| < 2 h_ij, minimum image.
struct Reference {
  const Domain &dom;
  const Cloud  &c;
  KernelType    kern;

  // f(i, j, x_ij, h_ij, r, W_ij, grad_i W_ij)
  void ForPairs(const std::function<void(PetscInt, PetscInt, Vec2, PetscReal, PetscReal, PetscReal, Vec2)> &f) const
  {
    const bool wl = kern == KernelType::WendlandC2;
    for (PetscInt i = 0; i < c.n; i++)
      for (PetscInt j = 0; j < c.n; j++) {
        if (j == i) continue;
        const Vec2      d   = dom.Separation(c.x[i], c.x[j]);
        const PetscReal hij = 0.5 * (c.h[i] + c.h[j]), r = std::sqrt(Norm2(d));
        if (!(r < 2.0 * hij && r > 0.0)) continue;
        const PetscReal W  = wl ? wendland::W(r, hij) : kernel::W(r, hij);
        const PetscReal dw = wl ? wendland::dWdr(r, hij) : kernel::dWdr(r, hij);
        f(i, j, d, hij, r, W, (dw / r) * d);
      }
  }
};

Vec2 Contract(const Stress &A, Vec2 g)
{
  return {A.xx * g.x + A.xy * g.y, A.xy * g.x + A.yy * g.y};
}

void Flat(const std::vector<Vec2> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Vec2 &q : a) f.insert(f.end(), {q.x, q.y});
}
void Flat(const std::vector<PetscReal> &a, std::vector<PetscReal> &f)
{
  f = a;
}
void Flat(const std::vector<Grad2> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Grad2 &q : a) f.insert(f.end(), {q.xx, q.xy, q.yx, q.yy});
}

const PetscReal kTol = 1e-12;
// The first n entries of the stage's array against the reference: |out - ref| <= kTol max |ref|, max |ref| > 0.
template <class T>
bool Compare(const std::vector<T> &out_all, const std::vector<T> &ref, PetscReal *err_rel)
{
  std::vector<PetscReal> fo, fr;
  std::vector<T>         out(out_all.begin(), out_all.begin() + std::min(out_all.size(), ref.size()));
  Flat(out, fo);
  Flat(ref, fr);
  if (fo.size() != fr.size()) {
    *err_rel = INFINITY;
    return false;
  }
  PetscReal rmax = 0.0, err = 0.0;
  for (size_t k = 0; k < fr.size(); k++) {
    rmax = std::max(rmax, std::abs(fr[k]));
    err  = std::max(err, std::abs(fo[k] - fr[k]));
  }
  *err_rel = rmax > 0.0 ? err / rmax : err;
  return rmax > 0.0 && std::isfinite(err) && err <= kTol * rmax;
}

PetscErrorCode Verdict(const std::string &what, bool ok, PetscReal err, PetscBool verbose)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s: %s\n", what.c_str(), ok ? "yes" : "no"));
  if (verbose) {
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  (largest difference %.3e of the largest value)\n", (double)err));
  }
  PetscFunctionReturn(0);
}
} // namespace

int main(int argc, char **argv)
{
  Sim       sim;
  PetscBool drop = PETSC_FALSE, verbose = PETSC_FALSE;
  PetscInt  nside = 14;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-drop_pair", &drop, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-verbose", &verbose, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nside", &nside, NULL));

  PetscCall(SimCreate(PETSC_COMM_SELF, &sim));
  PetscCall(MaterialTableLoad(PETSC_COMM_SELF, MCSPH_SHARE_DIR "/materials.dat", sim->materials));
  {
    Body al, cu;
    PetscCall(MaterialTableFind(sim->materials, "aluminium", al.material));
    PetscCall(MaterialTableFind(sim->materials, "copper", cu.material));
    cu.material.strength = StrengthModel::None; // a fluid body: S = 0 there
    al.name              = "target";
    cu.name              = "projectile";
    sim->bodies          = {al, cu};
  }
  PetscCall(SchemeCreate_Conventional(&sim->ops));
  Scheme &sc          = sim->scheme;
  sc.kernel           = KernelType::CubicSpline;
  sc.av_alpha         = 1.0;
  sc.av_beta          = 1.0;
  sc.art_stress_eps   = 0.3;
  sc.xsph_eps         = 0.5;
  sim->pipeline.has_S = true;
  sim->pipeline.has_e = true;
  Particles P         = sim->particles;
  P->geom_n.kernel = P->geom_star.kernel = sc.kernel;

  const PetscReal dx = 1.0e-4, hmax = 1.1 * sc.hdx * dx, skin = sc.skin * hmax,
                  reach = (kernel::kSupport + sc.skin) * hmax;
  Domain dom;
  dom.lo[0]       = -3.0 * dx;
  dom.hi[0]       = (nside + 3) * dx;
  dom.lo[1]       = 0.0;
  dom.hi[1]       = nside * dx;
  dom.periodic[1] = PETSC_TRUE;
  for (int d = 0; d < 2; d++) {
    dom.ncell[d] = std::max((PetscInt)1, (PetscInt)std::floor(dom.Length(d) / reach));
    dom.cell[d]  = dom.Length(d) / dom.ncell[d];
  }
  PetscCheck(dom.ncell[1] >= 3, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "-nside too small for a periodic direction");
  PetscCall(ParticlesSetFields(P, true, true));
  PetscCall(ParticlesSetUp(P, dom, reach, skin));
  {
    const PetscInt                         N = nside * nside;
    PetscInt                               first;
    std::mt19937                           gen(20240607);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    DM                                     swarm = P->swarm;
    PetscCall(ParticlesAddPoints(P, N, &first));
    Field<Vec2>       x, v, vp, vs, xs;
    Field<PetscReal>  m, rho, p, e, h;
    Field<Stress>     S;
    Field<PetscInt>   body;
    Field<PetscInt64> pid;
    PetscCall(x.Get(swarm, field::x));
    PetscCall(v.Get(swarm, field::v));
    PetscCall(vp.Get(swarm, field::v_prev));
    PetscCall(vs.Get(swarm, field::v_star));
    PetscCall(xs.Get(swarm, field::x_star));
    PetscCall(m.Get(swarm, field::m));
    PetscCall(rho.Get(swarm, field::rho));
    PetscCall(p.Get(swarm, field::p));
    PetscCall(e.Get(swarm, field::e));
    PetscCall(h.Get(swarm, field::h));
    PetscCall(S.Get(swarm, field::S));
    PetscCall(body.Get(swarm, field::body));
    PetscCall(pid.Get(swarm, field::pid));
    for (PetscInt k = 0; k < N; k++) {
      const PetscInt  q = first + k, a = k % nside, b = k / nside;
      const PetscInt  bd  = U(gen) > 0.5 ? 1 : 0; // a quarter (fluid) copper, scattered among the aluminium
      const Material &mat = sim->bodies[bd].material;
      const PetscReal r0 = mat.rho0(), vs0 = 200.0, s0 = 2.0e8;
      x[q]    = {(a + 0.5 + 0.3 * U(gen)) * dx, (b + 0.5 + 0.3 * U(gen)) * dx};
      xs[q]   = x[q];
      v[q]    = {vs0 * U(gen), vs0 * U(gen)};
      vp[q]   = v[q];
      vs[q]   = v[q];
      m[q]    = r0 * dx * dx * (1.0 + 0.05 * U(gen));
      rho[q]  = r0 * (1.0 + 0.02 * U(gen));
      e[q]    = 1.0e5 * (1.0 + 0.5 * U(gen));
      p[q]    = 0.0; // from the EOS below
      h[q]    = sc.hdx * dx * (1.0 + 0.1 * U(gen));
      S[q]    = mat.HasStrength() ? Stress{s0 * U(gen), s0 * U(gen), s0 * U(gen), s0 * U(gen)}
                                  : Stress{0.0, 0.0, 0.0, 0.0};
      body[q] = bd;
      pid[q]  = k;
    }
  }
  PetscBool reordered;
  PetscCall(ParticlesMigrate(P, &reordered));
  PetscCall(ParticlesBuildNeighbours(P));
  PetscCall(StageEOS(sim, 0.0)); // p = p(rho, e), the first stage of the conventional list after the geometry
  Cloud c;
  PetscCall(ReadCloud(sim, c));
  const PetscInt n = c.n;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles: %" PetscInt_FMT ", ghosts: %" PetscInt_FMT "\n", n, P->halo.ng));

  // The scratch as ConventionalStep sizes it.
  {
    auto &s = sim->scratch.conv;
    for (auto *a : {&s.acc, &s.vpos, &s.xstart, &s.v_n}) a->resize(n);
    for (auto *a : {&s.dedt, &s.drho, &s.vol, &s.pr, &s.cs, &s.rho_n, &s.e_n}) a->resize(n);
    for (auto *a : {&s.Sr_n, &s.R, &s.S_n}) a->resize(n);
    s.L.resize(n);
    s.tension.resize(n);
    sim->scratch.step.av_phimax.resize(n);
  }

  // Per-particle inputs of the references: sound speed (floored as the stage and the step limit do) and the
  // artificial-stress tensor.
  std::vector<PetscReal> cs(n);
  std::vector<Stress>    R(n);
  PetscInt               ntens = 0, ncomp = 0;
  for (PetscInt i = 0; i < n; i++) {
    const eos::Model &mdl = sim->bodies[c.body[i]].material.eos;
    cs[i] = std::sqrt(std::max(eos::SoundSpeed2(mdl, c.rho[i], c.e[i]), 0.01 * eos::ReferenceSoundSpeed2(mdl)));
    R[i]  = pair::ArtificialStressTensor(c.S[i], c.p[i], c.rho[i], sc.art_stress_eps);
    if (R[i].xx != 0.0 || R[i].yy != 0.0 || R[i].xy != 0.0) ntens++;
    if (c.p[i] > 0.0) ncomp++;
  }
  {
    PetscInt periodic = 0, unequal = 0;
    for (PetscInt i = 0; i < n; i++)
      for (PetscInt j = i + 1; j < n; j++) {
        const PetscReal hij = 0.5 * (c.h[i] + c.h[j]);
        if (Norm2(P->domain.Separation(c.x[i], c.x[j])) >= 4.0 * hij * hij) continue;
        if (std::abs(c.x[i].y - c.x[j].y) > 0.5 * P->domain.Length(1)) periodic++;
        if (c.h[i] != c.h[j]) unequal++;
      }
    PetscCall(
      PetscPrintf(PETSC_COMM_SELF, "interacting pairs across the periodic edge: %s\n", periodic > 0 ? "yes" : "no"));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "interacting pairs of unequal h: %s\n", unequal > 0 ? "yes" : "no"));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles in compression and in tension (EOS p): %s\n",
                          ncomp > 0 && ncomp < n ? "yes" : "no"));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles with a tensile principal stress: %s\n",
                          ntens > 0 && ntens < n ? "yes" : "no"));
  }

  // The geometry of pass 0 (geom_n), by the scheme's own stage; -drop_pair then removes one interacting pair.
  sim->scratch.conv.pass = 0;
  PetscCall(StageConvGeometry(sim, 0.0));
  PetscCheck(sim->scratch.conv.geom == &P->geom_n, PETSC_COMM_SELF, PETSC_ERR_PLIB, "pass 0 must use geom_n");
  if (drop) {
    PairGeometry &g       = P->geom_n;
    bool          dropped = false;
    for (size_t k = 0; k < g.i.size() && !dropped; k++) {
      const PetscInt i = g.i[k], j = g.j[k];
      if (c.body[i] != 0 || c.body[j] != 0 || Dot(c.v[i] - c.v[j], P->domain.Separation(c.x[i], c.x[j])) >= 0.0)
        continue;
      const bool ti = R[i].xx != 0.0 || R[i].yy != 0.0 || R[i].xy != 0.0;
      const bool tj = R[j].xx != 0.0 || R[j].yy != 0.0 || R[j].xy != 0.0;
      if (!ti && !tj) continue;
      g.i.erase(g.i.begin() + k);
      g.j.erase(g.j.begin() + k);
      g.gradW.erase(g.gradW.begin() + k);
      g.active--;
      dropped = true;
    }
    PetscCheck(dropped, PETSC_COMM_SELF, PETSC_ERR_PLIB, "no pair to drop");
  }

  const Reference ref{P->domain, c, sc.kernel};
  auto           &s = sim->scratch.conv;
  bool            ok;
  PetscReal       err;

  // Continuity, Eqs. 7-8 and 14: L_i = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij, drho_i/dt = -rho_i tr L_i.
  {
    std::vector<Grad2>     L(n, Grad2{0.0, 0.0, 0.0, 0.0});
    std::vector<PetscReal> drho(n, 0.0);
    ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, PetscReal, PetscReal, Vec2 g) {
      const PetscReal V  = c.m[j] / c.rho[j];
      const Vec2      dv = c.v[j] - c.v[i];
      L[i].xx += V * dv.x * g.x;
      L[i].xy += V * dv.x * g.y;
      L[i].yx += V * dv.y * g.x;
      L[i].yy += V * dv.y * g.y;
      drho[i] += c.rho[i] * V * Dot(c.v[i] - c.v[j], g); // Eq. 14 summed directly, not through tr L
    });
    PetscCall(StageConvContinuity(sim, 0.0));
    ok = Compare(s.L, L, &err);
    PetscCall(Verdict("conv velocity gradient L (Eqs. 7-8) matches brute force", ok, err, verbose));
    ok = Compare(s.drho, drho, &err);
    PetscCall(Verdict("conv continuity (Eq. 14) matches brute force", ok, err, verbose));
  }
  // Momentum and energy, Eqs. 15-16 with sigma = S - p I: a_i = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2) . g,
  // de_i/dt = sum_j m_j (1/2) (v_j - v_i) . [(sigma_i/rho_i^2 + sigma_j/rho_j^2) . g].
  {
    std::vector<Vec2>      acc(n, Vec2{0.0, 0.0});
    std::vector<PetscReal> dedt(n, 0.0);
    ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, PetscReal, PetscReal, Vec2 g) {
      const PetscReal ri = c.rho[i] * c.rho[i], rj = c.rho[j] * c.rho[j];
      const Stress    B{(c.S[i].xx - c.p[i]) / ri + (c.S[j].xx - c.p[j]) / rj, c.S[i].xy / ri + c.S[j].xy / rj,
                     (c.S[i].yy - c.p[i]) / ri + (c.S[j].yy - c.p[j]) / rj, 0.0};
      const Vec2      b = Contract(B, g);
      acc[i]            = acc[i] + c.m[j] * b;
      dedt[i] += 0.5 * c.m[j] * Dot(c.v[j] - c.v[i], b);
    });
    PetscCall(StageConvMomentum(sim, 0.0));
    ok = Compare(s.acc, acc, &err);
    PetscCall(Verdict("conv momentum (Eq. 15) matches brute force", ok, err, verbose));
    ok = Compare(s.dedt, dedt, &err);
    PetscCall(Verdict("conv energy (Eq. 16) matches brute force", ok, err, verbose));
  }
  // Artificial viscosity, Eqs. 20-21: -Pi_ij I in the bracket; av_phimax_i = max_j |phi_ij| (approaching pairs).
  {
    std::vector<Vec2>      acc(n, Vec2{0.0, 0.0});
    std::vector<PetscReal> dedt(n, 0.0), phimax(n, 0.0);
    ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, PetscReal, PetscReal, Vec2 g) {
      const PetscReal phi = pair::ViscosityPhi(c.v[i] - c.v[j], d, hij, sc.av_eta);
      if (phi == 0.0) return;
      const PetscReal Pi = pair::ArtificialViscosity(phi, 0.5 * (cs[i] + cs[j]), 0.5 * (c.rho[i] + c.rho[j]),
                                                     sc.av_alpha, sc.av_beta);
      phimax[i]          = std::max(phimax[i], std::abs(phi));
      acc[i]             = acc[i] - (c.m[j] * Pi) * g;
      dedt[i] += 0.5 * c.m[j] * Pi * Dot(c.v[i] - c.v[j], g);
    });
    std::fill(s.acc.begin(), s.acc.end(), Vec2{0.0, 0.0});
    std::fill(s.dedt.begin(), s.dedt.end(), 0.0);
    PetscCall(StageArtificialViscosity(sim, 0.0));
    ok = Compare(s.acc, acc, &err);
    PetscCall(Verdict("conv artificial viscosity: acceleration matches brute force", ok, err, verbose));
    ok = Compare(s.dedt, dedt, &err);
    PetscCall(Verdict("conv artificial viscosity: heating matches brute force", ok, err, verbose));
    ok = Compare(sim->scratch.step.av_phimax, phimax, &err);
    PetscCall(Verdict("conv artificial viscosity: av_phimax matches brute force", ok, err, verbose));
  }
  // Artificial stress: f_ij^n (R_i + R_j) . g with f_ij = W(r_ij, h_ij) / W(h_ij / hdx, h_ij).
  {
    std::vector<Vec2>      acc(n, Vec2{0.0, 0.0});
    std::vector<PetscReal> dedt(n, 0.0);
    const bool             wl = sc.kernel == KernelType::WendlandC2;
    ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal hij, PetscReal, PetscReal W, Vec2 g) {
      const PetscReal dp  = hij / sc.hdx;
      const PetscReal Wdp = wl ? wendland::W(dp, hij) : kernel::W(dp, hij);
      const PetscReal f   = std::pow(W / Wdp, sc.art_stress_n);
      const Stress    B{R[i].xx + R[j].xx, R[i].xy + R[j].xy, R[i].yy + R[j].yy, 0.0};
      const Vec2      b = f * Contract(B, g);
      acc[i]            = acc[i] + c.m[j] * b;
      dedt[i] += 0.5 * c.m[j] * Dot(c.v[j] - c.v[i], b);
    });
    std::fill(s.acc.begin(), s.acc.end(), Vec2{0.0, 0.0});
    std::fill(s.dedt.begin(), s.dedt.end(), 0.0);
    PetscCall(StageArtificialStress(sim, 0.0));
    ok = Compare(s.acc, acc, &err);
    PetscCall(Verdict("conv artificial stress: acceleration matches brute force", ok, err, verbose));
    ok = Compare(s.dedt, dedt, &err);
    PetscCall(Verdict("conv artificial stress: work matches brute force", ok, err, verbose));
  }
  // XSPH: vpos_i = v_i + eps sum_j 2 m_j W_ij / (rho_i + rho_j) (v_j - v_i). Compared as vpos - v (the XSPH
  // correction itself), so that the tolerance is relative to the correction and not to v.
  {
    std::vector<Vec2> corr(n, Vec2{0.0, 0.0}), out(n);
    ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, PetscReal, PetscReal W, Vec2) {
      corr[i] = corr[i] + (sc.xsph_eps * 2.0 * c.m[j] * W / (c.rho[i] + c.rho[j])) * (c.v[j] - c.v[i]);
    });
    PetscCall(StageXSPH(sim, 0.0));
    for (PetscInt i = 0; i < n; i++) out[i] = s.vpos[i] - c.v[i];
    ok = Compare(out, corr, &err);
    PetscCall(Verdict("conv XSPH (vpos) matches brute force", ok, err, verbose));
  }
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
    args: -malloc_dump
  test:
    suffix: drop_pair
    args: -drop_pair -malloc_dump
TEST*/
