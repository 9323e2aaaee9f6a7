// Checks each pair stage of the MCSPH scheme (src/schemes/mcsph/) against a brute-force O(N^2) reference, on one
// rank and without a case (the SWIFT habit): a Sim is put together by hand (two bodies of share/materials.dat, the
// scheme's defaults, the strength and energy fields) over a particle layer filled directly with a small random cloud
// (jittered lattice, so no two particles coincide; h varying by +-10 % so that h_ij = (h_i + h_j)/2 matters; periodic
// in y, so that pairs across the periodic edge take the minimum image). Every field is random, within physical ranges.
// For each stage the state is put back, the ghost arrays refreshed as the step does, the stage run, and its output
// field compared with the same quantity summed over ALL ordered pairs (i, j != i) with |x_ij| < 2 h_ij, the kernel
// gradient dW/dr(r, h_ij) x_ij / r taken from include/mcsph/kernels/ directly: the reference never sees the pair list,
// the cell list or the pair geometry. Per-particle functions that are not pair sums (the EOS sound speed, the Jaumann
// rate of a velocity gradient, the artificial-stress tensor of one particle) are reused; they have their own tests.
//
// Each stage runs with a step dt chosen so that its increment dt * rate is as large as the field it updates; a
// particle's output must then match the reference to 1e-12 of the largest increment. The reference adds the same
// terms in another order (i's sum over all j instead of the half list's i-j pairs), so the two differ by a few
// ulps times the number of neighbours (about 30), some 1e-15 relative; a missing pair, a wrong sign or a missing
// factor changes some particle's rate by about 1/30 of its size, twelve orders of magnitude above the tolerance.
//
// Two configurations: the geometry of the start of the step for every stage (-mcsph_predicted_geometry 0), and the
// predicted geometry r* = r + v** dt of Eq. 23.3 (StagePredictedGeometry) for the continuity, pressure, energy,
// Jaumann and density stages, there with -mcsph_energy_velocity centred (and the remedies' work deferred to the
// energy stage) and -mcsph_jaumann_velocity new. With -drop_pair one interacting pair is removed from the pair
// geometry after it is computed (as a broken pair loop would miss it): every verdict must then turn to "no".
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>
#include <petscsys.h>
#include "mcsph/eos.hpp"
#include "mcsph/halo.hpp"
#include "mcsph/kernels/kernel.hpp"
#include "mcsph/material.hpp"
#include "mcsph/particles.hpp"
#include "mcsph/sim.hpp"
#include "mcsph/stages.hpp"
#include "mcsph/stages/conventional_terms.hpp"
#include "mcsph/strength.hpp"
#include "mcsph/swarm.hpp"

using namespace mcsph;

namespace {
// The owned particles' fields, by local index.
struct Cloud {
  std::vector<Vec2>       x, v, vp, vs;
  std::vector<PetscReal>  m, rho, p, e, h, rho_n;
  std::vector<Stress>     S;
  std::vector<PetscInt>   body;
  std::vector<PetscInt64> pid;
  PetscInt                n = 0;
};

PetscErrorCode ReadCloud(Sim sim, Cloud &c)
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

// Puts the state of c back into the swarm (the stages change v, v_star, rho, e, S) and refreshes every ghost array
// the stages read, as the step's halo refreshes do (one rank has no ghosts, but the arrays get their owned part).
PetscErrorCode WriteCloud(Sim sim, const Cloud &c)
{
  DM               swarm = sim->particles->swarm;
  Ghosted         &g     = sim->particles->ghost;
  Field<Vec2>      v, vp, vs;
  Field<PetscReal> rho, p, e;
  Field<Stress>    S;

  PetscFunctionBeginUser;
  PetscCall(v.Get(swarm, field::v));
  PetscCall(vp.Get(swarm, field::v_prev));
  PetscCall(vs.Get(swarm, field::v_star));
  PetscCall(rho.Get(swarm, field::rho));
  PetscCall(p.Get(swarm, field::p));
  PetscCall(e.Get(swarm, field::e));
  PetscCall(S.Get(swarm, field::S));
  for (PetscInt i = 0; i < c.n; i++) {
    v[i]   = c.v[i];
    vp[i]  = c.vp[i];
    vs[i]  = c.vs[i];
    rho[i] = c.rho[i];
    p[i]   = c.p[i];
    e[i]   = c.e[i];
    S[i]   = c.S[i];
  }
  PetscCall(v.Restore());
  PetscCall(vp.Restore());
  PetscCall(vs.Restore());
  PetscCall(rho.Restore());
  PetscCall(p.Restore());
  PetscCall(e.Restore());
  PetscCall(S.Restore());
  PetscCall(HaloUpdateFields(sim->particles,
                             {
                               {field::x,      g.x     },
                               {field::v,      g.v     },
                               {field::v_prev, g.v_prev},
                               {field::v_star, g.v_star},
                               {field::rho,    g.rho   },
                               {field::p,      g.p     },
                               {field::e,      g.e     },
                               {field::S,      g.S     }
  }));
  sim->scratch.step.xstart = c.x;
  sim->scratch.step.rho_n  = c.rho_n;
  PetscFunctionReturn(0);
}

// The brute-force reference: every ordered pair (i, j != i) of the cloud with |x_ij| < 2 h_ij (the pairs interacting
// at the start of the step), with grad_i W_ij on r(t - dt) and on the geometry of the continuity step (r* when
// predicted: zero for a pair that has left the support there).
struct Reference {
  const Domain &dom;
  const Cloud  &c;
  KernelType    kern;
  bool          predicted = false;
  PetscReal     dt_geom   = 0.0;

  Vec2 Grad(Vec2 d, PetscReal hij) const
  {
    const PetscReal r = std::sqrt(Norm2(d));
    if (!(r < 2.0 * hij && r > 0.0)) return {0.0, 0.0};
    const PetscReal dw = kern == KernelType::WendlandC2 ? wendland::dWdr(r, hij) : kernel::dWdr(r, hij);
    return (dw / r) * d;
  }
  // f(i, j, x_ij, h_ij, grad_i W_ij on r(t - dt), grad_i W_ij on the continuity step's geometry)
  void ForPairs(const std::function<void(PetscInt, PetscInt, Vec2, PetscReal, Vec2, Vec2)> &f) const
  {
    for (PetscInt i = 0; i < c.n; i++)
      for (PetscInt j = 0; j < c.n; j++) {
        if (j == i) continue;
        const Vec2      d   = dom.Separation(c.x[i], c.x[j]);
        const PetscReal hij = 0.5 * (c.h[i] + c.h[j]), r2 = Norm2(d);
        if (!(r2 < 4.0 * hij * hij && r2 > 0.0)) continue;
        const Vec2 gn = Grad(d, hij);
        Vec2       gs = gn;
        if (predicted) gs = Grad(dom.Separation(c.x[i] + dt_geom * c.vs[i], c.x[j] + dt_geom * c.vs[j]), hij);
        f(i, j, d, hij, gn, gs);
      }
  }
};

Stress Scaled(const Stress &S, PetscReal rho)
{
  return {S.xx / (rho * rho), S.xy / (rho * rho), S.yy / (rho * rho), S.zz / (rho * rho)};
}
Vec2 Contract(const Stress &A, Vec2 g) // (A . g) for a symmetric in-plane tensor
{
  return {A.xx * g.x + A.xy * g.y, A.xy * g.x + A.yy * g.y};
}
Stress Sum(const Stress &a, const Stress &b)
{
  return {a.xx + b.xx, a.xy + b.xy, a.yy + b.yy, a.zz + b.zz};
}

// Components of a per-particle quantity, for one comparison routine.
void Flat(const std::vector<Vec2> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Vec2 &q : a) f.insert(f.end(), {q.x, q.y});
}
void Flat(const std::vector<PetscReal> &a, std::vector<PetscReal> &f)
{
  f = a;
}
void Flat(const std::vector<Stress> &a, std::vector<PetscReal> &f)
{
  f.clear();
  for (const Stress &q : a) f.insert(f.end(), {q.xx, q.xy, q.yy, q.zz});
}

// A stage's rate (its increment per unit dt) from the reference, and the swarm field it updates.
template <class T>
struct Check {
  const char    *field;
  std::vector<T> in, rate; // the field before the stage, and the reference rate: out = in + dt rate
};

template <class T>
PetscErrorCode ReadField(Sim sim, const char *name, PetscInt n, std::vector<T> &out)
{
  Field<T> f;
  PetscFunctionBeginUser;
  PetscCall(f.Get(sim->particles->swarm, name));
  out.assign(f.data, f.data + n);
  PetscFunctionReturn(0);
}

PetscReal MaxAbs(const std::vector<PetscReal> &a)
{
  PetscReal m = 0.0;
  for (PetscReal q : a) m = std::max(m, std::abs(q));
  return m;
}

// Runs the stage from state c with the dt that makes the increment of the checked field as large as the field, and
// compares the field with in + dt rate: |out - expected| <= tol * max |dt rate| for every component.
const PetscReal kTol = 1e-12;
template <class T>
PetscErrorCode RunAndCompare(Sim sim, const Cloud &c, StageFn stage, const Check<T> &chk,
                             const std::function<PetscErrorCode()> &before, bool *ok, PetscReal *err_rel)
{
  std::vector<PetscReal> fin, frate, fout;
  std::vector<T>         out;

  PetscFunctionBeginUser;
  Flat(chk.in, fin);
  Flat(chk.rate, frate);
  const PetscReal rmax = MaxAbs(frate), fmax = MaxAbs(fin);
  const PetscReal dt = rmax > 0.0 ? (fmax > 0.0 ? fmax / rmax : 1.0) : 1.0;
  PetscCall(WriteCloud(sim, c));
  if (before) PetscCall(before());
  PetscCall((*stage)(sim, dt));
  PetscCall(ReadField(sim, chk.field, c.n, out));
  Flat(out, fout);
  PetscReal err = 0.0;
  for (size_t k = 0; k < fout.size(); k++) err = std::max(err, std::abs(fout[k] - (fin[k] + dt * frate[k])));
  *err_rel = rmax > 0.0 ? err / (dt * rmax) : err;
  *ok      = rmax > 0.0 && std::isfinite(err) && err <= kTol * dt * rmax;
  PetscFunctionReturn(0);
}

PetscErrorCode Verdict(const std::string &what, bool ok, PetscReal err, PetscBool verbose)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s: %s\n", what.c_str(), ok ? "yes" : "no"));
  if (verbose)
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  (largest difference %.3e of the largest increment)\n", (double)err));
  PetscFunctionReturn(0);
}
} // namespace

int main(int argc, char **argv)
{
  Sim       sim;
  PetscBool drop = PETSC_FALSE, verbose = PETSC_FALSE, wendland_kernel = PETSC_FALSE;
  PetscInt  nside = 14;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-drop_pair", &drop, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-verbose", &verbose, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-wendland", &wendland_kernel, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nside", &nside, NULL));

  // The run without a case: bodies, scheme and pipeline fields by hand.
  PetscCall(SimCreate(PETSC_COMM_SELF, &sim));
  PetscCall(MaterialTableLoad(PETSC_COMM_SELF, MCSPH_SHARE_DIR "/materials.dat", sim->materials));
  {
    Body al, cu;
    PetscCall(MaterialTableFind(sim->materials, "aluminium", al.material));
    PetscCall(MaterialTableFind(sim->materials, "copper", cu.material));
    cu.material.strength = StrengthModel::None; // a fluid body: the Jaumann stage must leave its S alone
    al.name              = "target";
    cu.name              = "projectile";
    sim->bodies          = {al, cu};
  }
  Scheme &sc          = sim->scheme;
  sc.kernel           = wendland_kernel ? KernelType::WendlandC2 : KernelType::CubicSpline;
  sc.av_alpha         = 1.0; // the remedies on, with non-trivial constants
  sc.av_beta          = 2.0;
  sc.av_eta           = 0.1;
  sc.art_stress_eps   = 0.3;
  sc.art_stress_n     = 4.0;
  sim->pipeline.has_S = true;
  sim->pipeline.has_e = true;
  Particles P         = sim->particles;
  P->geom_n.kernel = P->geom_star.kernel = sc.kernel;

  // A jittered nside x nside lattice of spacing dx: no two particles closer than 0.4 dx.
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
      vp[q]   = {vs0 * U(gen), vs0 * U(gen)};
      vs[q]   = {vs0 * U(gen), vs0 * U(gen)};
      m[q]    = r0 * dx * dx * (1.0 + 0.05 * U(gen));
      rho[q]  = r0 * (1.0 + 0.02 * U(gen));
      e[q]    = 1.0e5 * (1.0 + 0.5 * U(gen));
      p[q]    = 1.0e9 * U(gen); // both signs: tension gives the artificial stress something to do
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
  Cloud c;
  PetscCall(ReadCloud(sim, c));
  {
    std::mt19937                           gen(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    c.rho_n.resize(c.n);
    for (PetscInt i = 0; i < c.n; i++) c.rho_n[i] = c.rho[i] * (1.0 + 0.01 * U(gen)); // rho(t - dt), not rho*
  }
  PetscCall(WriteCloud(sim, c));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "particles: %" PetscInt_FMT ", ghosts: %" PetscInt_FMT "\n", c.n, P->halo.ng));
  {
    // The cloud exercises what the stages must get right: pairs across the periodic edge (minimum image) and pairs
    // of unequal h (h_ij).
    PetscInt periodic = 0, unequal = 0;
    for (PetscInt i = 0; i < c.n; i++)
      for (PetscInt j = i + 1; j < c.n; j++) {
        const PetscReal hij = 0.5 * (c.h[i] + c.h[j]);
        if (Norm2(P->domain.Separation(c.x[i], c.x[j])) >= 4.0 * hij * hij) continue;
        if (std::abs(c.x[i].y - c.x[j].y) > 0.5 * P->domain.Length(1)) periodic++;
        if (c.h[i] != c.h[j]) unequal++;
      }
    PetscCall(
      PetscPrintf(PETSC_COMM_SELF, "interacting pairs across the periodic edge: %s\n", periodic > 0 ? "yes" : "no"));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "interacting pairs of unequal h: %s\n", unequal > 0 ? "yes" : "no"));
  }

  // The pair geometry of the start of the step, as SimStep computes it; -drop_pair then removes one interacting
  // pair (an approaching pair with an end in the strength body, away from the copper body's fluid).
  const PetscReal dt_geom  = 0.1 * dx / 200.0; // one step's motion: a tenth of the spacing at the fastest speed
  auto            geometry = [&](bool predicted) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(WriteCloud(sim, c));
    PetscCall(PairGeometryCompute(P->domain, P->pairs, P->ghost.x.data(), P->ghost.h.data(), P->geom_n));
    if (drop) {
      PairGeometry &g = P->geom_n;
      for (size_t k = 0; k < g.i.size(); k++) {
        const PetscInt i = g.i[k], j = g.j[k];
        if (c.body[i] != 0 || c.body[j] != 0 || Dot(c.v[i] - c.v[j], P->domain.Separation(c.x[i], c.x[j])) >= 0.0)
          continue;
        g.i.erase(g.i.begin() + k);
        g.j.erase(g.j.begin() + k);
        g.gradW.erase(g.gradW.begin() + k);
        g.active--;
        break;
      }
    }
    if (predicted) PetscCall(StagePredictedGeometry(sim, dt_geom));
    PetscFunctionReturn(0);
  };

  for (int config = 0; config < 2; config++) {
    const bool predicted    = config == 1;
    sc.predicted_geometry   = predicted ? PETSC_TRUE : PETSC_FALSE;
    sc.energy_velocity      = predicted ? EnergyVelocity::Centred : EnergyVelocity::New;
    sc.jaumann_velocity     = predicted ? JaumannVelocity::New : JaumannVelocity::Star;
    const bool        defer = sc.energy_velocity == EnergyVelocity::Centred;
    const std::string tag   = predicted ? "[r* geometry, centred energy, Jaumann of v(t)] " : "[r(t - dt) geometry] ";
    PetscCall(geometry(predicted));
    const Reference ref{P->domain, c, sc.kernel, predicted, dt_geom};
    const PetscInt  n = c.n;
    bool            ok;
    PetscReal       err;

    // Deviatoric, Eq. 23.2: v** += dt sum_j m_j (S_i/rho_i^2 + S_j/rho_j^2) . grad_i W_ij on r(t - dt).
    {
      Check<Vec2> chk{field::v_star, c.vs, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, Vec2 gn, Vec2) {
        chk.rate[i] = chk.rate[i] + c.m[j] * Contract(Sum(Scaled(c.S[i], c.rho[i]), Scaled(c.S[j], c.rho[j])), gn);
      });
      PetscCall(RunAndCompare(sim, c, StageDeviatoric, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "deviatoric (Eq. 23.2) matches brute force", ok, err, verbose));
    }
    // Continuity, Eq. 24: rho* = rho - rho dt sum_j (m_j/rho_j) (v**_j - v**_i) . grad_i W_ij.
    {
      Check<PetscReal> chk{field::rho, c.rho, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, Vec2, Vec2 gs) {
        chk.rate[i] -= c.rho[i] * (c.m[j] / c.rho[j]) * Dot(c.vs[j] - c.vs[i], gs);
      });
      PetscCall(RunAndCompare(sim, c, StageContinuity, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "continuity (Eq. 24) matches brute force", ok, err, verbose));
    }
    // Pressure correction, Eqs. 25.1-25.2: v(t) = v** - dt sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij.
    {
      Check<Vec2> chk{field::v, c.vs, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, Vec2, Vec2 gs) {
        chk.rate[i] = chk.rate[i] - (c.m[j] * (c.p[i] / (c.rho[i] * c.rho[i]) + c.p[j] / (c.rho[j] * c.rho[j]))) * gs;
      });
      PetscCall(RunAndCompare(sim, c, StagePressureCorrection, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "pressure correction (Eqs. 25.1-25.2) matches brute force", ok, err, verbose));
    }
    // The remedies (not MCSPH), on r(t - dt): Monaghan's artificial viscosity into v(t) and e, and the artificial
    // stress into v* and e; their pair brackets, for the energy stage when it books their work.
    std::vector<PetscReal> c_s(n);
    for (PetscInt i = 0; i < n; i++) {
      const eos::Model &mdl = sim->bodies[c.body[i]].material.eos;
      c_s[i] = std::sqrt(std::max(eos::SoundSpeed2(mdl, c.rho[i], c.e[i]), 0.01 * eos::ReferenceSoundSpeed2(mdl)));
    }
    auto av_pi = [&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, PetscReal *phi) {
      const PetscReal vx = Dot(c.v[i] - c.v[j], d);
      *phi               = vx < 0.0 ? hij * vx / (Norm2(d) + sc.av_eta * sc.av_eta * hij * hij) : 0.0;
      return (-sc.av_alpha * 0.5 * (c_s[i] + c_s[j]) * *phi + sc.av_beta * *phi * *phi) / (0.5 * (c.rho[i] + c.rho[j]));
    };
    std::vector<Stress> R(n);
    for (PetscInt i = 0; i < n; i++) R[i] = pair::ArtificialStressTensor(c.S[i], c.p[i], c.rho[i], sc.art_stress_eps);
    auto as_bracket = [&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, Vec2 gn) {
      const PetscReal r = std::sqrt(Norm2(d)), dp = hij / sc.hdx;
      const PetscReal f = std::pow(KernelW(sc.kernel, r, hij) / KernelW(sc.kernel, dp, hij), sc.art_stress_n);
      return f * Contract(Sum(R[i], R[j]), gn);
    };
    auto clear_remedies = [&]() -> PetscErrorCode {
      sim->scratch.step.remedy_b.clear();
      return 0;
    };
    {
      Check<Vec2>            chk_v{field::v, c.v, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      Check<PetscReal>       chk_e{field::e, c.e, std::vector<PetscReal>(n, 0.0)};
      std::vector<PetscReal> phimax(n, 0.0);
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, Vec2 gn, Vec2) {
        PetscReal       phi;
        const PetscReal Pi = av_pi(i, j, d, hij, &phi);
        if (phi == 0.0) return;
        phimax[i]     = std::max(phimax[i], std::abs(phi));
        chk_v.rate[i] = chk_v.rate[i] - (c.m[j] * Pi) * gn;
        if (!defer) chk_e.rate[i] += 0.5 * c.m[j] * Pi * Dot(c.v[i] - c.v[j], gn);
      });
      bool      ok_e, ok_s = true;
      PetscReal err_e;
      PetscCall(RunAndCompare(sim, c, StageRemedyArtificialViscosity, chk_v, clear_remedies, &ok, &err));
      const std::vector<PetscReal> &sig = sim->scratch.step.av_signal; // signal speed of the next step's limit
      ok_s                              = (PetscInt)sig.size() == n;
      for (PetscInt i = 0; ok_s && i < n; i++)
        ok_s = std::abs(sig[i] - 0.6 * (sc.av_alpha * c_s[i] + sc.av_beta * phimax[i])) <=
          kTol * 0.6 * sc.av_alpha * c_s[i];
      if (defer) { // the heating is left to the energy stage: e unchanged
        std::vector<PetscReal> e_out;
        PetscCall(ReadField(sim, field::e, n, e_out));
        ok_e  = e_out == c.e;
        err_e = 0.0;
      } else PetscCall(RunAndCompare(sim, c, StageRemedyArtificialViscosity, chk_e, clear_remedies, &ok_e, &err_e));
      PetscCall(Verdict(tag + "artificial viscosity remedy: acceleration matches brute force", ok, err, verbose));
      PetscCall(Verdict(tag +
                          (defer ? "artificial viscosity remedy: heating left to the energy stage"
                                 : "artificial viscosity remedy: heating matches brute force"),
                        ok_e, err_e, verbose));
      PetscCall(Verdict(tag + "artificial viscosity remedy: signal speed matches brute force", ok_s, 0.0, PETSC_FALSE));
    }
    {
      Check<Vec2>      chk_v{field::v_star, c.vs, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      Check<PetscReal> chk_e{field::e, c.e, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, Vec2 gn, Vec2) {
        const Vec2 b  = as_bracket(i, j, d, hij, gn);
        chk_v.rate[i] = chk_v.rate[i] + c.m[j] * b;
        if (!defer) chk_e.rate[i] += 0.5 * c.m[j] * Dot(c.vs[j] - c.vs[i], b);
      });
      bool      ok_e;
      PetscReal err_e;
      PetscCall(RunAndCompare(sim, c, StageRemedyArtificialStress, chk_v, clear_remedies, &ok, &err));
      if (defer) {
        std::vector<PetscReal> e_out;
        PetscCall(ReadField(sim, field::e, n, e_out));
        ok_e  = e_out == c.e;
        err_e = 0.0;
      } else PetscCall(RunAndCompare(sim, c, StageRemedyArtificialStress, chk_e, clear_remedies, &ok_e, &err_e));
      PetscCall(Verdict(tag + "artificial stress remedy: acceleration matches brute force", ok, err, verbose));
      PetscCall(Verdict(tag +
                          (defer ? "artificial stress remedy: work left to the energy stage"
                                 : "artificial stress remedy: work matches brute force"),
                        ok_e, err_e, verbose));
    }
    // Energy, Eqs. 19, 26 in the form of Eq. 16: de_i/dt = sum_j m_j (1/2) (u_j - u_i) . b_ij with the brackets of the
    // deviatoric step (on r(t - dt)), of the pressure correction (on the continuity step's geometry) and, when
    // deferred, of the remedies; u = v(t), or (v(t) + v(t - dt))/2 when centred.
    {
      Check<PetscReal> chk{field::e, c.e, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, Vec2 gn, Vec2 gs) {
        const Vec2 ui = defer ? 0.5 * (c.v[i] + c.vp[i]) : c.v[i], uj = defer ? 0.5 * (c.v[j] + c.vp[j]) : c.v[j];
        Vec2       b = Contract(Sum(Scaled(c.S[i], c.rho[i]), Scaled(c.S[j], c.rho[j])), gn) -
          (c.p[i] / (c.rho[i] * c.rho[i]) + c.p[j] / (c.rho[j] * c.rho[j])) * gs;
        if (defer) {
          PetscReal phi;
          b = b - av_pi(i, j, d, hij, &phi) * gn + as_bracket(i, j, d, hij, gn);
        }
        chk.rate[i] += 0.5 * c.m[j] * Dot(uj - ui, b);
      });
      // The products the energy stage consumes (S/rho^2 of the deviatoric step, p/rho^2 of the pressure correction,
      // the remedies' brackets), made by those stages on the same state.
      auto products = [&]() -> PetscErrorCode {
        PetscFunctionBeginUser;
        sim->scratch.step.remedy_b.clear();
        PetscCall(StageDeviatoric(sim, 0.0));
        PetscCall(StagePressureCorrection(sim, 0.0));
        if (defer) {
          PetscCall(StageRemedyArtificialStress(sim, 0.0));
          PetscCall(StageRemedyArtificialViscosity(sim, 0.0));
        }
        PetscCall(WriteCloud(sim, c));
        PetscFunctionReturn(0);
      };
      PetscCall(RunAndCompare(sim, c, StageEnergy, chk, products, &ok, &err));
      PetscCall(Verdict(tag +
                          (defer ? "energy (Eqs. 19, 26) with the remedies' work matches brute force"
                                 : "energy (Eqs. 19, 26) matches brute force"),
                        ok, err, verbose));
    }
    // Jaumann, Eqs. 27-29: S += dt rate(S, L) with L_i^ab = sum_j (m_j/rho_j) (u_j - u_i)^a (grad_i W_ij)^b, u = v**
    // (or v(t)); the fluid body keeps S.
    {
      const std::vector<Vec2> &u = sc.jaumann_velocity == JaumannVelocity::Star ? c.vs : c.v;
      std::vector<Grad2>       L(n, Grad2{0.0, 0.0, 0.0, 0.0});
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, Vec2, Vec2 gs) {
        const PetscReal V  = c.m[j] / c.rho[j];
        const Vec2      du = u[j] - u[i];
        L[i].xx += V * du.x * gs.x;
        L[i].xy += V * du.x * gs.y;
        L[i].yx += V * du.y * gs.x;
        L[i].yy += V * du.y * gs.y;
      });
      Check<Stress> chk{field::S, c.S, std::vector<Stress>(n, Stress{0.0, 0.0, 0.0, 0.0})};
      for (PetscInt i = 0; i < n; i++) {
        const Material &mat = sim->bodies[c.body[i]].material;
        if (mat.HasStrength()) chk.rate[i] = strength::JaumannRate(c.S[i], L[i], mat.mu, sc.keep_szz);
      }
      PetscCall(RunAndCompare(sim, c, StageJaumann, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "Jaumann (Eqs. 27-29) matches brute force", ok, err, verbose));
    }
    // Density (-mcsph_density_update motion): rho(t) = rho_n - rho_n dt sum_j (m_j/rho*_j) (w_j - w_i) . grad_i W_ij,
    // w = (v(t) + v(t - dt))/2, from rho_n (the start of the step), not rho*.
    {
      Check<PetscReal> chk{field::rho, c.rho, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, Vec2, Vec2 gs) {
        chk.rate[i] -= c.rho_n[i] * (c.m[j] / c.rho[j]) * Dot(0.5 * (c.v[j] + c.vp[j]) - 0.5 * (c.v[i] + c.vp[i]), gs);
      });
      // out = rho_n + dt rate: compare the increment over rho_n, as the stage starts from rho_n.
      Check<PetscReal> chk_n{field::rho, c.rho_n, chk.rate};
      PetscCall(RunAndCompare(sim, c, StageDensity, chk_n, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "density (motion update) matches brute force", ok, err, verbose));
    }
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
    suffix: wendland
    args: -wendland -malloc_dump
    output_file: output/test_stages_0.out
  test:
    suffix: drop_pair
    args: -drop_pair -malloc_dump
TEST*/
