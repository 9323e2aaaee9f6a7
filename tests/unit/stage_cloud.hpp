#pragma once
// The small random particle cloud of the brute-force stage tests (test_stages.cpp for the MCSPH scheme,
// test_conv_stages.cpp for the conventional one), on one rank and without a case: a Sim put together by hand with two
// bodies of share/materials.dat (aluminium with strength, copper as a fluid) over a particle layer filled directly
// with a jittered nside x nside lattice (no two particles closer than 0.4 dx; h varying by +-10 % so that
// h_ij = (h_i + h_j)/2 matters; periodic in y, so that pairs across the periodic edge take the minimum image; free
// surfaces at both ends in x). Every field is random within physical ranges. Also here: the reference's pair loop over
// ALL ordered pairs (i, j != i) with |x_ij| < 2 h_ij and the kernel taken from include/mcsph/kernels/ directly (never
// the pair list, the cell list or the pair geometry), the removal of one pair for -drop_pair, and the verdict lines.
// What each test checks, and how, stays in the test.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>
#include <petscsys.h>
#include "mcsph/kernels/kernel.hpp"
#include "mcsph/material.hpp"
#include "mcsph/particles.hpp"
#include "mcsph/sim.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph::stage_cloud {
inline constexpr PetscReal kSpacing = 1.0e-4; // dx of the lattice
inline constexpr PetscReal kTol     = 1e-12; // relative tolerance of every comparison (each test says relative to what)

// The Sim without a case: the materials table and the two bodies, target (aluminium) and projectile (copper, made a
// fluid: S = 0 there, and the stress update must leave it alone). The scheme is the test's to set next.
inline PetscErrorCode CreateTwoBodySim(Sim *sim)
{
  PetscFunctionBeginUser;
  PetscCall(SimCreate(PETSC_COMM_SELF, sim));
  PetscCall(MaterialTableLoad(PETSC_COMM_SELF, MCSPH_SHARE_DIR "/materials.dat", (*sim)->materials));
  Body al, cu;
  PetscCall(MaterialTableFind((*sim)->materials, "aluminium", al.material));
  PetscCall(MaterialTableFind((*sim)->materials, "copper", cu.material));
  cu.material.strength = StrengthModel::None;
  al.name              = "target";
  cu.name              = "projectile";
  (*sim)->bodies       = {al, cu};
  PetscFunctionReturn(0);
}

// What the lattice draws besides x, v, m, rho, e, h, S and the body (the draws are in a fixed order, so that a test's
// cloud does not change with the other test's needs).
struct LatticeDraws {
  bool own_v_prev_star = true; // v(t - dt) and v** drawn on their own (else both are v)
  bool random_p        = true; // p drawn within +-1e9 Pa, both signs (else 0, for the test's EOS to set)
};

// Fills the particle layer of sim (its scheme set: kernel, hdx, skin) with the jittered nside x nside lattice, a
// quarter of it copper scattered among the aluminium, migrates it and builds the neighbour list.
inline PetscErrorCode FillLattice(Sim sim, PetscInt nside, const LatticeDraws &draws)
{
  const Scheme   &sc = sim->scheme;
  Particles       P  = sim->particles;
  const PetscReal dx = kSpacing, hmax = 1.1 * sc.hdx * dx, skin = sc.skin * hmax,
                  reach = (kernel::kSupport + sc.skin) * hmax;
  Domain    dom;
  PetscBool reordered;

  PetscFunctionBeginUser;
  P->geom_n.kernel = P->geom_star.kernel = sc.kernel;
  dom.lo[0]                              = -3.0 * dx;
  dom.hi[0]                              = (nside + 3) * dx;
  dom.lo[1]                              = 0.0;
  dom.hi[1]                              = nside * dx;
  dom.periodic[1]                        = PETSC_TRUE;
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
      vp[q]   = draws.own_v_prev_star ? Vec2{vs0 * U(gen), vs0 * U(gen)} : v[q];
      vs[q]   = draws.own_v_prev_star ? Vec2{vs0 * U(gen), vs0 * U(gen)} : v[q];
      m[q]    = r0 * dx * dx * (1.0 + 0.05 * U(gen));
      rho[q]  = r0 * (1.0 + 0.02 * U(gen));
      e[q]    = 1.0e5 * (1.0 + 0.5 * U(gen));
      p[q]    = draws.random_p ? 1.0e9 * U(gen) : 0.0;
      h[q]    = sc.hdx * dx * (1.0 + 0.1 * U(gen));
      S[q]    = mat.HasStrength() ? Stress{s0 * U(gen), s0 * U(gen), s0 * U(gen), s0 * U(gen)}
                                  : Stress{0.0, 0.0, 0.0, 0.0};
      body[q] = bd;
      pid[q]  = k;
    }
  }
  PetscCall(ParticlesMigrate(P, &reordered));
  PetscCall(ParticlesBuildNeighbours(P));
  PetscFunctionReturn(0);
}

// The owned particles' fields, by local index.
struct Cloud {
  std::vector<Vec2>       x, v, vp, vs;
  std::vector<PetscReal>  m, rho, p, e, h;
  std::vector<Stress>     S;
  std::vector<PetscInt>   body;
  std::vector<PetscInt64> pid;
  PetscInt                n = 0;
};

inline PetscErrorCode ReadCloud(Sim sim, Cloud &c)
{
  DM                swarm = sim->particles->swarm;
  Field<Vec2>       x, v, vp, vs;
  Field<PetscReal>  m, rho, p, e, h;
  Field<Stress>     S;
  Field<PetscInt>   body;
  Field<PetscInt64> pid;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &c.n));
  PetscCall(x.Get(swarm, field::x));
  PetscCall(v.Get(swarm, field::v));
  PetscCall(vp.Get(swarm, field::v_prev));
  PetscCall(vs.Get(swarm, field::v_star));
  PetscCall(m.Get(swarm, field::m));
  PetscCall(rho.Get(swarm, field::rho));
  PetscCall(p.Get(swarm, field::p));
  PetscCall(e.Get(swarm, field::e));
  PetscCall(h.Get(swarm, field::h));
  PetscCall(S.Get(swarm, field::S));
  PetscCall(body.Get(swarm, field::body));
  PetscCall(pid.Get(swarm, field::pid));
  const PetscInt n = c.n;
  c.x.assign(x.data, x.data + n);
  c.v.assign(v.data, v.data + n);
  c.vp.assign(vp.data, vp.data + n);
  c.vs.assign(vs.data, vs.data + n);
  c.m.assign(m.data, m.data + n);
  c.rho.assign(rho.data, rho.data + n);
  c.p.assign(p.data, p.data + n);
  c.e.assign(e.data, e.data + n);
  c.h.assign(h.data, h.data + n);
  c.S.assign(S.data, S.data + n);
  c.body.assign(body.data, body.data + n);
  c.pid.assign(pid.data, pid.data + n);
  PetscFunctionReturn(0);
}

// The particle count and what the cloud exercises that the stages must get right: interacting pairs across the
// periodic edge (minimum image) and of unequal h (h_ij).
inline PetscErrorCode PrintCloud(Sim sim, const Cloud &c)
{
  const Domain &dom      = sim->particles->domain;
  PetscInt      periodic = 0, unequal = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles: %" PetscInt_FMT ", ghosts: %" PetscInt_FMT "\n", c.n,
                        sim->particles->halo.ng));
  for (PetscInt i = 0; i < c.n; i++)
    for (PetscInt j = i + 1; j < c.n; j++) {
      const PetscReal hij = 0.5 * (c.h[i] + c.h[j]);
      if (Norm2(dom.Separation(c.x[i], c.x[j])) >= 4.0 * hij * hij) continue;
      if (std::abs(c.x[i].y - c.x[j].y) > 0.5 * dom.Length(1)) periodic++;
      if (c.h[i] != c.h[j]) unequal++;
    }
  PetscCall(
    PetscPrintf(PETSC_COMM_SELF, "interacting pairs across the periodic edge: %s\n", periodic > 0 ? "yes" : "no"));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "interacting pairs of unequal h: %s\n", unequal > 0 ? "yes" : "no"));
  PetscFunctionReturn(0);
}

// The kernel of the reference, from include/mcsph/kernels/ directly: W(r, h) and grad_i W_ij = dW/dr(r, h) x_ij / r
// for the separation d = x_i - x_j (zero outside the support and for coincident particles).
inline PetscReal RefW(KernelType kern, PetscReal r, PetscReal h)
{
  return kern == KernelType::WendlandC2 ? wendland::W(r, h) : kernel::W(r, h);
}
inline Vec2 RefGradW(KernelType kern, Vec2 d, PetscReal hij)
{
  const PetscReal r = std::sqrt(Norm2(d));
  if (!(r < 2.0 * hij && r > 0.0)) return {0.0, 0.0};
  const PetscReal dw = kern == KernelType::WendlandC2 ? wendland::dWdr(r, hij) : kernel::dWdr(r, hij);
  return (dw / r) * d;
}

// The reference's pair loop: f(i, j, x_ij, h_ij) for every ordered pair (i, j != i) of the cloud with
// |x_ij| < 2 h_ij, x_ij = x_i - x_j the minimum image.
template <class F>
void ForPairs(const Domain &dom, const Cloud &c, F &&f)
{
  for (PetscInt i = 0; i < c.n; i++)
    for (PetscInt j = 0; j < c.n; j++) {
      if (j == i) continue;
      const Vec2      d   = dom.Separation(c.x[i], c.x[j]);
      const PetscReal hij = 0.5 * (c.h[i] + c.h[j]), r2 = Norm2(d);
      if (!(r2 < 4.0 * hij * hij && r2 > 0.0)) continue;
      f(i, j, d, hij);
    }
}

// -drop_pair: removes from g (and from `like`, a geometry indexed like g, when given) the first interacting pair with
// both ends in the strength body (body 0), approaching, and for which also(i, j) holds, as a broken pair loop would
// miss it. False when there is no such pair.
inline bool DropPair(const Domain &dom, const Cloud &c, const std::function<bool(PetscInt, PetscInt)> &also,
                     PairGeometry &g, PairGeometry *like = nullptr)
{
  auto erase = [](std::vector<Vec2> &a, size_t k) {
    if (k < a.size()) a.erase(a.begin() + (std::ptrdiff_t)k);
  };
  for (size_t k = 0; k < g.i.size(); k++) {
    const PetscInt i = g.i[k], j = g.j[k];
    if (c.body[i] != 0 || c.body[j] != 0 || Dot(c.v[i] - c.v[j], dom.Separation(c.x[i], c.x[j])) >= 0.0) continue;
    if (also && !also(i, j)) continue;
    g.i.erase(g.i.begin() + (std::ptrdiff_t)k);
    g.j.erase(g.j.begin() + (std::ptrdiff_t)k);
    for (PairGeometry *q : {&g, like}) {
      if (!q) continue;
      erase(q->gradW, k);
      erase(q->gradWj, k);
      q->active--;
    }
    return true;
  }
  return false;
}

// (A . g) for a symmetric in-plane tensor.
inline Vec2 Contract(const Stress &A, Vec2 g)
{
  return {A.xx * g.x + A.xy * g.y, A.xy * g.x + A.yy * g.y};
}

// Components of a per-particle quantity, for one comparison routine.
inline void Flat(const std::vector<Vec2> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Vec2 &q : a) f.insert(f.end(), {q.x, q.y});
}
inline void Flat(const std::vector<PetscReal> &a, std::vector<PetscReal> &f)
{
  f = a;
}
inline void Flat(const std::vector<Stress> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Stress &q : a) f.insert(f.end(), {q.xx, q.xy, q.yy, q.zz});
}
inline void Flat(const std::vector<Grad2> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Grad2 &q : a) f.insert(f.end(), {q.xx, q.xy, q.yx, q.yy});
}

// One verdict line, "what: yes|no"; with verbose also the largest difference relative to `scale` (what the test
// measures it against).
inline PetscErrorCode Verdict(const std::string &what, bool ok, PetscReal err, PetscBool verbose, const char *scale)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s: %s\n", what.c_str(), ok ? "yes" : "no"));
  if (verbose) PetscCall(PetscPrintf(PETSC_COMM_SELF, "  (largest difference %.3e of the %s)\n", (double)err, scale));
  PetscFunctionReturn(0);
}
} // namespace mcsph::stage_cloud
