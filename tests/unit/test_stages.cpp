// Checks each pair stage of the MCSPH scheme (src/schemes/mcsph/) against a brute-force O(N^2) reference, on one
// rank and without a case (the SWIFT habit), over the random cloud of stage_cloud.hpp: a Sim put together by hand
// (two bodies of share/materials.dat, the scheme's defaults, the strength and energy fields) over a particle layer
// filled directly with a jittered lattice (no two particles coincide; h varying by +-10 % so that h_ij =
// (h_i + h_j)/2 matters; periodic in y, so that pairs across the periodic edge take the minimum image; free surfaces
// at both ends in x). Every field is random, within physical ranges. For each stage the state is put back, the ghost
// arrays refreshed as the step does, the stage run, and its output field compared with the same quantity summed over
// ALL ordered pairs (i, j != i) with |x_ij| < 2 h_ij, the kernel gradient dW/dr(r, h_ij) x_ij / r taken from
// include/mcsph/kernels/ directly: the reference never sees the pair list, the cell list or the pair geometry.
// Per-particle functions that are not pair sums (the EOS sound speed, the Jaumann rate of a velocity gradient, the
// artificial-stress tensor of one particle) are reused; they have their own tests.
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
//
// With -gradient_correction the same two configurations run with -mcsph_gradient_correction linear instead: the
// pair geometry of r(t - dt) corrected by PairGeometryCorrect as SimStep does, that of r* by StagePredictedGeometry.
// The reference forms B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij itself over the same pairs (V_j = m_j/rho_j, on
// each geometry its positions and kernel gradients), takes the identity where det B_i < 0.1 (the rule of
// pair::InverseOrIdentity) and otherwise solves B_i^T g_i = grad_i W_ij, and each stage's sum takes each particle's
// own corrected gradient as the stage does (in particle i's sum over j: g_i in i's own terms, g_j = B_j^-T grad_i
// W_ij in j's; the energy: each particle books the work of its own stress and pressure). The output says whether
// some particle took the identity fallback and that the correction matters (the plain gradient of a linear field is
// off by more than 1 % somewhere: at the free surfaces), and checks the pair geometry's corrected gradients on their
// own, without the stages: the SPH gradient of the linear field f = a . x, sum_j V_j (f_j - f_i) g_i, is a to 1e-12
// of |a| for every particle whose B is invertible (the reference's own gradients must pass the same check before
// they judge, or the test stops). On the random cloud every B is invertible (det B from about 0.2 to 1.2); -stray
// moves one particle past the free surface, where only kernel tails reach it (det B ~ 1e-5), so that the fallback is
// exercised too. The tolerance stays 1e-12: B is summed in another order here, and solving with it multiplies those
// few ulps by its condition number, a few units on this cloud, which keeps the differences at some 1e-15 of the
// increments (-verbose prints them, and the range of det B); the correction itself changes the rates by 20 to 70 %
// of the largest increment.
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
#include "stage_cloud.hpp"

using namespace mcsph;
using namespace mcsph::stage_cloud;

namespace {
// Puts the state of c back into the swarm (the stages change v, v_star, rho, e, S) and refreshes every ghost array
// the stages read, as the step's halo refreshes do (one rank has no ghosts, but the arrays get their owned part);
// rho_n is rho(t - dt), which the density stage starts from.
PetscErrorCode WriteCloud(Sim sim, const Cloud &c, const std::vector<PetscReal> &rho_n)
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
  sim->scratch.step.rho_n  = rho_n;
  PetscFunctionReturn(0);
}

// The kernel gradients of one ordered pair (i, j) in particle i's sums, in i's convention (grad_i W_ij): the one of
// i's own terms and the one of j's, on r(t - dt) (ni, nj) and on the continuity step's geometry (si, sj). All four
// are grad_i W_ij on their geometry, except with the gradient correction: B_i^-T grad_i W_ij and B_j^-T grad_i W_ij.
struct PairGrads {
  Vec2 ni, nj, si, sj;
};

const PetscReal kDetMin = 0.1;         // below it B_i is replaced by the identity (pair::InverseOrIdentity)
const Vec2      kLinear = {0.7, -1.3}; // grad f of the linear field f = a . x of the correction's checks

// The brute-force reference: every ordered pair (i, j != i) of the cloud with |x_ij| < 2 h_ij (the pairs interacting
// at the start of the step), with grad_i W_ij on r(t - dt) and on the geometry of the continuity step (r* when
// predicted: zero for a pair that has left the support there); corrected, B_i of each geometry summed over the same
// pairs (SetUp) and each particle's gradient B_i^-T grad_i W_ij.
struct Reference {
  const Domain      &dom;
  const Cloud       &c;
  KernelType         kern;
  bool               predicted = false, corrected = false;
  PetscReal          dt_geom = 0.0;
  std::vector<Grad2> B[2]; // B_i on r(t - dt) and on the continuity step's geometry (corrected)

  // Particle i's position on r(t - dt) (geo 0) or on the continuity step's geometry (geo 1).
  Vec2 X(PetscInt i, int geo) const { return geo == 1 && predicted ? c.x[i] + dt_geom * c.vs[i] : c.x[i]; }
  // f(i, j, h_ij, x_ij and grad_i W_ij on r(t - dt), x_ij and grad_i W_ij on the continuity step's geometry)
  template <class F>
  void ForRawPairs(F &&f) const
  {
    stage_cloud::ForPairs(dom, c, [&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij) {
      const Vec2 gn = RefGradW(kern, d, hij);
      if (!predicted) return f(i, j, hij, d, gn, d, gn);
      const Vec2 ds = dom.Separation(X(i, 1), X(j, 1));
      f(i, j, hij, d, gn, ds, RefGradW(kern, ds, hij));
    });
  }
  void SetUp()
  {
    if (!corrected) return;
    for (auto &b : B) b.assign(c.n, Grad2{0.0, 0.0, 0.0, 0.0});
    ForRawPairs([&](PetscInt i, PetscInt j, PetscReal, Vec2 d, Vec2 gn, Vec2 ds, Vec2 gs) {
      const PetscReal V = c.m[j] / c.rho[j]; // (x_j - x_i)^a (grad_i W_ij)^b, x_j - x_i = -x_ij
      for (int geo = 0; geo < 2; geo++) {
        const Vec2 dx = geo ? ds : d, g = geo ? gs : gn;
        B[geo][i].xx -= V * dx.x * g.x;
        B[geo][i].xy -= V * dx.x * g.y;
        B[geo][i].yx -= V * dx.y * g.x;
        B[geo][i].yy -= V * dx.y * g.y;
      }
    });
  }
  static bool Invertible(const Grad2 &b) { return b.xx * b.yy - b.xy * b.yx >= kDetMin; }
  // B^-T g, the solution of B^T y = g by Cramer's rule, where B is invertible; g itself (the identity) elsewhere.
  static Vec2 Corrected(const Grad2 &b, Vec2 g)
  {
    const PetscReal det = b.xx * b.yy - b.xy * b.yx;
    if (!(det >= kDetMin)) return g;
    return {(b.yy * g.x - b.yx * g.y) / det, (b.xx * g.y - b.xy * g.x) / det};
  }
  // f(i, j, x_ij, h_ij, the gradients of i's sum)
  template <class F>
  void ForPairs(F &&f) const
  {
    ForRawPairs([&](PetscInt i, PetscInt j, PetscReal hij, Vec2 d, Vec2 gn, Vec2, Vec2 gs) {
      PairGrads g{gn, gn, gs, gs};
      if (corrected)
        g = {Corrected(B[0][i], gn), Corrected(B[0][j], gn), Corrected(B[1][i], gs), Corrected(B[1][j], gs)};
      f(i, j, d, hij, g);
    });
  }
  // The particles whose B is invertible on a geometry (every one when not corrected).
  std::vector<bool> Regular(int geo) const
  {
    std::vector<bool> r(c.n, true);
    if (corrected)
      for (PetscInt i = 0; i < c.n; i++) r[i] = Invertible(B[geo][i]);
    return r;
  }
  // The SPH gradient of f = a . x on a geometry, sum_j V_j (f_j - f_i) g_i with the plain or the corrected g_i
  // (f_j - f_i = -a . x_ij: the field is linear across the periodic edge too, in the minimum image).
  std::vector<Vec2> LinearGradient(int geo, bool with_correction) const
  {
    std::vector<Vec2> grad(c.n, Vec2{0.0, 0.0});
    ForRawPairs([&](PetscInt i, PetscInt j, PetscReal, Vec2 d, Vec2 gn, Vec2 ds, Vec2 gs) {
      const Vec2      dx = geo ? ds : d, g = geo ? gs : gn;
      const PetscReal df = -Dot(kLinear, dx);
      grad[i]            = grad[i] + (c.m[j] / c.rho[j] * df) * (with_correction ? Corrected(B[geo][i], g) : g);
    });
    return grad;
  }
};

// The largest error of a gradient of f = a . x over the particles `use` selects, relative to |a| (largest component).
PetscReal LinearError(const std::vector<Vec2> &grad, const std::vector<bool> &use)
{
  PetscReal err = 0.0;
  for (size_t i = 0; i < grad.size(); i++)
    if (use[i]) err = std::max({err, std::abs(grad[i].x - kLinear.x), std::abs(grad[i].y - kLinear.y)});
  return err / std::max(std::abs(kLinear.x), std::abs(kLinear.y));
}

// The same gradient with the pair geometry's kernel gradients: g.gradW in i's sum, g.gradWj (GradJ) in j's, over the
// interacting pairs of `pairs` (g may be the geometry of r*, which holds only the gradients).
std::vector<Vec2> GeometryLinearGradient(const Reference &ref, const PairGeometry &pairs, const PairGeometry &g,
                                         int geo)
{
  const Cloud      &c = ref.c;
  std::vector<Vec2> grad(c.n, Vec2{0.0, 0.0});
  for (size_t k = 0; k < pairs.i.size(); k++) {
    const PetscInt  i = pairs.i[k], j = pairs.j[k];
    const PetscReal df = -Dot(kLinear, ref.dom.Separation(ref.X(i, geo), ref.X(j, geo)));
    grad[i]            = grad[i] + (c.m[j] / c.rho[j] * df) * g.gradW[k];
    grad[j]            = grad[j] + (c.m[i] / c.rho[i] * df) * GradJ(g, k);
  }
  return grad;
}

Stress Scaled(const Stress &S, PetscReal rho)
{
  return {S.xx / (rho * rho), S.xy / (rho * rho), S.yy / (rho * rho), S.zz / (rho * rho)};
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
template <class T>
PetscErrorCode RunAndCompare(Sim sim, const Cloud &c, const std::vector<PetscReal> &rho_n, StageFn stage,
                             const Check<T> &chk, const std::function<PetscErrorCode()> &before, bool *ok,
                             PetscReal *err_rel)
{
  std::vector<PetscReal> fin, frate, fout;
  std::vector<T>         out;

  PetscFunctionBeginUser;
  Flat(chk.in, fin);
  Flat(chk.rate, frate);
  const PetscReal rmax = MaxAbs(frate), fmax = MaxAbs(fin);
  const PetscReal dt = rmax > 0.0 ? (fmax > 0.0 ? fmax / rmax : 1.0) : 1.0;
  PetscCall(WriteCloud(sim, c, rho_n));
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
  return stage_cloud::Verdict(what, ok, err, verbose, "largest increment");
}
} // namespace

int main(int argc, char **argv)
{
  Sim       sim;
  PetscBool drop = PETSC_FALSE, verbose = PETSC_FALSE, wendland_kernel = PETSC_FALSE, gc = PETSC_FALSE,
            stray = PETSC_FALSE;
  PetscInt nside  = 14;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-drop_pair", &drop, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-verbose", &verbose, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-wendland", &wendland_kernel, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-gradient_correction", &gc, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-stray", &stray, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nside", &nside, NULL));

  // The run without a case: bodies, scheme and pipeline fields by hand.
  PetscCall(CreateTwoBodySim(&sim));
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
  PetscCall(FillLattice(sim, nside, LatticeDraws{}));
  if (stray) { // one particle moved off the lattice, past the free surface: only the kernel tails of a few reach it
    Field<Vec2> x, xs;
    PetscCall(x.Get(P->swarm, field::x));
    PetscCall(xs.Get(P->swarm, field::x_star));
    x[0].x = xs[0].x = -1.5 * kSpacing;
    PetscCall(x.Restore());
    PetscCall(xs.Restore());
    PetscCall(ParticlesBuildNeighbours(P));
  }
  Cloud c;
  PetscCall(ReadCloud(sim, c));
  std::vector<PetscReal> rho_n(c.n); // rho(t - dt), not rho*
  {
    std::mt19937                           gen(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (PetscInt i = 0; i < c.n; i++) rho_n[i] = c.rho[i] * (1.0 + 0.01 * U(gen));
  }
  PetscCall(WriteCloud(sim, c, rho_n));
  PetscCall(PrintCloud(sim, c));

  // The pair geometry of the start of the step as SimStep computes it (corrected as SimStep does, when corrected),
  // and that of r* when predicted (StagePredictedGeometry, which corrects it); -drop_pair then removes one interacting
  // pair from both (an approaching pair with both ends in the strength body, away from the copper body's fluid).
  const PetscReal dt_geom  = 0.1 * kSpacing / 200.0; // one step's motion: a tenth of the spacing at the fastest speed
  auto            geometry = [&](bool predicted, bool corrected) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(WriteCloud(sim, c, rho_n));
    PetscCall(PairGeometryCompute(P->domain, P->pairs, P->ghost.x.data(), P->ghost.h.data(), P->geom_n));
    P->geom_n.gradWj.clear(); // a geometry of an earlier configuration keeps it (PairGeometryCompute leaves it)
    P->geom_star.gradWj.clear();
    if (corrected) PetscCall(PairGeometryCorrect(sim, P->ghost.x.data(), P->geom_n));
    if (predicted) PetscCall(StagePredictedGeometry(sim, dt_geom));
    if (drop)
      PetscCheck(DropPair(P->domain, c, nullptr, P->geom_n, predicted ? &P->geom_star : nullptr), PETSC_COMM_SELF,
                            PETSC_ERR_PLIB, "no pair to drop");
    PetscFunctionReturn(0);
  };

  for (int config = 0; config < 2; config++) {
    const bool predicted = config == 1, corrected = gc;
    sc.predicted_geometry  = predicted ? PETSC_TRUE : PETSC_FALSE;
    sc.energy_velocity     = predicted ? EnergyVelocity::Centred : EnergyVelocity::New;
    sc.jaumann_velocity    = predicted ? JaumannVelocity::New : JaumannVelocity::Star;
    sc.gradient_correction = corrected ? GradientCorrection::Linear : GradientCorrection::None;
    const bool  defer      = sc.energy_velocity == EnergyVelocity::Centred;
    std::string tag        = predicted ? "[r* geometry, centred energy, Jaumann of v(t)] " : "[r(t - dt) geometry] ";
    if (corrected) tag.insert(1, "corrected gradient, ");
    PetscCall(geometry(predicted, corrected));
    Reference ref{P->domain, c, sc.kernel, predicted, corrected, dt_geom, {}};
    ref.SetUp();
    const PetscInt n = c.n;
    bool           ok;
    PetscReal      err;

    // The correction itself, on each geometry the stages of this configuration use: whether some particle's B took
    // the identity fallback, that the plain gradient of a linear field is off somewhere (so that the correction is
    // exercised), and that the pair geometry's corrected gradients make it exact wherever B is invertible.
    for (int geo = 0; corrected && geo < (predicted ? 2 : 1); geo++) {
      const std::string       on           = geo ? " on r*" : " on r(t - dt)";
      const std::vector<bool> regular      = ref.Regular(geo);
      const bool              any_fallback = std::find(regular.begin(), regular.end(), false) != regular.end();
      const std::vector<bool> all(n, true);
      PetscCheck(LinearError(ref.LinearGradient(geo, true), regular) <= kTol, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "the reference's corrected gradient is not exact for a linear field");
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "%ssome particle's B on the identity fallback (det B < 0.1)%s: %s\n",
                            tag.c_str(), on.c_str(), any_fallback ? "yes" : "no"));
      if (verbose) {
        PetscReal lo = PETSC_MAX_REAL, hi = 0.0, lo_reg = PETSC_MAX_REAL;
        for (PetscInt i = 0; i < n; i++) {
          const Grad2    &b   = ref.B[geo][i];
          const PetscReal det = b.xx * b.yy - b.xy * b.yx;
          lo                  = std::min(lo, det);
          hi                  = std::max(hi, det);
          if (regular[i]) lo_reg = std::min(lo_reg, det);
        }
        PetscCall(PetscPrintf(PETSC_COMM_SELF, "  (det B from %.3g to %.3g; smallest above the fallback %.3g)\n",
                              (double)lo, (double)hi, (double)lo_reg));
      }
      PetscCall(PetscPrintf(PETSC_COMM_SELF,
                            "%splain gradient of a linear field off by more than 1 %% somewhere%s: %s\n", tag.c_str(),
                            on.c_str(), LinearError(ref.LinearGradient(geo, false), all) > 0.01 ? "yes" : "no"));
      err = LinearError(GeometryLinearGradient(ref, P->geom_n, geo ? P->geom_star : P->geom_n, geo), regular);
      PetscCall(stage_cloud::Verdict(tag + "corrected gradient of a linear field exact where B is invertible" + on,
                                     err <= kTol, err, verbose, "linear field's gradient"));
    }

    // Deviatoric, Eq. 23.2: v** += dt sum_j m_j (S_i/rho_i^2 . g_i + S_j/rho_j^2 . g_j) on r(t - dt).
    {
      Check<Vec2> chk{field::v_star, c.vs, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, const PairGrads &g) {
        chk.rate[i] = chk.rate[i] +
          c.m[j] * (Contract(Scaled(c.S[i], c.rho[i]), g.ni) + Contract(Scaled(c.S[j], c.rho[j]), g.nj));
      });
      PetscCall(RunAndCompare(sim, c, rho_n, StageDeviatoric, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "deviatoric (Eq. 23.2) matches brute force", ok, err, verbose));
    }
    // Continuity, Eq. 24: rho* = rho - rho dt sum_j (m_j/rho_j) (v**_j - v**_i) . g_i.
    {
      Check<PetscReal> chk{field::rho, c.rho, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, const PairGrads &g) {
        chk.rate[i] -= c.rho[i] * (c.m[j] / c.rho[j]) * Dot(c.vs[j] - c.vs[i], g.si);
      });
      PetscCall(RunAndCompare(sim, c, rho_n, StageContinuity, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "continuity (Eq. 24) matches brute force", ok, err, verbose));
    }
    // Pressure correction, Eqs. 25.1-25.2: v(t) = v** - dt sum_j m_j (p_i/rho_i^2 g_i + p_j/rho_j^2 g_j).
    {
      Check<Vec2> chk{field::v, c.vs, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, const PairGrads &g) {
        chk.rate[i] = chk.rate[i] -
          c.m[j] * ((c.p[i] / (c.rho[i] * c.rho[i])) * g.si + (c.p[j] / (c.rho[j] * c.rho[j])) * g.sj);
      });
      PetscCall(RunAndCompare(sim, c, rho_n, StagePressureCorrection, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "pressure correction (Eqs. 25.1-25.2) matches brute force", ok, err, verbose));
    }
    // The remedies (not MCSPH), on r(t - dt): Monaghan's artificial viscosity into v(t) and e, and the artificial
    // stress into v* and e; their pair brackets, for the energy stage when it books their work. The viscosity's
    // scalar Pi_ij takes the mean of the two particles' gradients (the one gradient when not corrected).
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
    auto as_bracket = [&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, const PairGrads &g) {
      const PetscReal r = std::sqrt(Norm2(d)), dp = hij / sc.hdx;
      const PetscReal f = std::pow(KernelW(sc.kernel, r, hij) / KernelW(sc.kernel, dp, hij), sc.art_stress_n);
      return f * (Contract(R[i], g.ni) + Contract(R[j], g.nj));
    };
    auto clear_remedies = [&]() -> PetscErrorCode {
      sim->scratch.step.remedy_b.clear();
      return 0;
    };
    {
      Check<Vec2>            chk_v{field::v, c.v, std::vector<Vec2>(n, Vec2{0.0, 0.0})};
      Check<PetscReal>       chk_e{field::e, c.e, std::vector<PetscReal>(n, 0.0)};
      std::vector<PetscReal> phimax(n, 0.0);
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, const PairGrads &g) {
        PetscReal       phi;
        const PetscReal Pi = av_pi(i, j, d, hij, &phi);
        if (phi == 0.0) return;
        const Vec2 gw = 0.5 * (g.ni + g.nj);
        phimax[i]     = std::max(phimax[i], std::abs(phi));
        chk_v.rate[i] = chk_v.rate[i] - (c.m[j] * Pi) * gw;
        if (!defer) chk_e.rate[i] += 0.5 * c.m[j] * Pi * Dot(c.v[i] - c.v[j], gw);
      });
      bool      ok_e, ok_s = true;
      PetscReal err_e;
      PetscCall(RunAndCompare(sim, c, rho_n, StageRemedyArtificialViscosity, chk_v, clear_remedies, &ok, &err));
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
      } else
        PetscCall(RunAndCompare(sim, c, rho_n, StageRemedyArtificialViscosity, chk_e, clear_remedies, &ok_e, &err_e));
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
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, const PairGrads &g) {
        const Vec2 b  = as_bracket(i, j, d, hij, g);
        chk_v.rate[i] = chk_v.rate[i] + c.m[j] * b;
        if (!defer) chk_e.rate[i] += 0.5 * c.m[j] * Dot(c.vs[j] - c.vs[i], b);
      });
      bool      ok_e;
      PetscReal err_e;
      PetscCall(RunAndCompare(sim, c, rho_n, StageRemedyArtificialStress, chk_v, clear_remedies, &ok, &err));
      if (defer) {
        std::vector<PetscReal> e_out;
        PetscCall(ReadField(sim, field::e, n, e_out));
        ok_e  = e_out == c.e;
        err_e = 0.0;
      } else PetscCall(RunAndCompare(sim, c, rho_n, StageRemedyArtificialStress, chk_e, clear_remedies, &ok_e, &err_e));
      PetscCall(Verdict(tag + "artificial stress remedy: acceleration matches brute force", ok, err, verbose));
      PetscCall(Verdict(tag +
                          (defer ? "artificial stress remedy: work left to the energy stage"
                                 : "artificial stress remedy: work matches brute force"),
                        ok_e, err_e, verbose));
    }
    // Energy, Eqs. 19, 26 in the form of Eq. 16: de_i/dt = sum_j m_j (1/2) (u_j - u_i) . b_ij with the brackets of the
    // deviatoric step (on r(t - dt)), of the pressure correction (on the continuity step's geometry) and, when
    // deferred, of the remedies; u = v(t), or (v(t) + v(t - dt))/2 when centred. Corrected, each particle books the
    // work of its own stress and pressure instead, de_i/dt = sum_j m_j (u_j - u_i) . (S_i/rho_i^2 . g_i -
    // p_i/rho_i^2 g_i*), and the remedies' brackets as before (energy.cpp).
    {
      Check<PetscReal> chk{field::e, c.e, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2 d, PetscReal hij, const PairGrads &g) {
        const Vec2      ui = defer ? 0.5 * (c.v[i] + c.vp[i]) : c.v[i], uj = defer ? 0.5 * (c.v[j] + c.vp[j]) : c.v[j];
        const Stress    Ai = Scaled(c.S[i], c.rho[i]), Aj = Scaled(c.S[j], c.rho[j]);
        const PetscReal pi = c.p[i] / (c.rho[i] * c.rho[i]), pj = c.p[j] / (c.rho[j] * c.rho[j]);
        Vec2            b{0.0, 0.0}; // the pair bracket booked half and half
        if (defer) {
          PetscReal phi;
          b = -av_pi(i, j, d, hij, &phi) * (0.5 * (g.ni + g.nj)) + as_bracket(i, j, d, hij, g);
        }
        if (corrected) chk.rate[i] += c.m[j] * Dot(uj - ui, Contract(Ai, g.ni) - pi * g.si);
        else b = b + Contract(Ai, g.ni) + Contract(Aj, g.nj) - (pi * g.si + pj * g.sj);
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
        PetscCall(WriteCloud(sim, c, rho_n));
        PetscFunctionReturn(0);
      };
      PetscCall(RunAndCompare(sim, c, rho_n, StageEnergy, chk, products, &ok, &err));
      PetscCall(Verdict(tag +
                          (defer ? "energy (Eqs. 19, 26) with the remedies' work matches brute force"
                                 : "energy (Eqs. 19, 26) matches brute force"),
                        ok, err, verbose));
    }
    // Jaumann, Eqs. 27-29: S += dt rate(S, L) with L_i^ab = sum_j (m_j/rho_j) (u_j - u_i)^a g_i^b, u = v** (or
    // v(t)); the fluid body keeps S.
    {
      const std::vector<Vec2> &u = sc.jaumann_velocity == JaumannVelocity::Star ? c.vs : c.v;
      std::vector<Grad2>       L(n, Grad2{0.0, 0.0, 0.0, 0.0});
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, const PairGrads &g) {
        const PetscReal V  = c.m[j] / c.rho[j];
        const Vec2      du = u[j] - u[i];
        L[i].xx += V * du.x * g.si.x;
        L[i].xy += V * du.x * g.si.y;
        L[i].yx += V * du.y * g.si.x;
        L[i].yy += V * du.y * g.si.y;
      });
      Check<Stress> chk{field::S, c.S, std::vector<Stress>(n, Stress{0.0, 0.0, 0.0, 0.0})};
      for (PetscInt i = 0; i < n; i++) {
        const Material &mat = sim->bodies[c.body[i]].material;
        if (mat.HasStrength()) chk.rate[i] = strength::JaumannRate(c.S[i], L[i], mat.mu, sc.keep_szz);
      }
      PetscCall(RunAndCompare(sim, c, rho_n, StageJaumann, chk, nullptr, &ok, &err));
      PetscCall(Verdict(tag + "Jaumann (Eqs. 27-29) matches brute force", ok, err, verbose));
    }
    // Density (-mcsph_density_update motion): rho(t) = rho_n - rho_n dt sum_j (m_j/rho*_j) (w_j - w_i) . g_i,
    // w = (v(t) + v(t - dt))/2, from rho_n (the start of the step), not rho*.
    {
      Check<PetscReal> chk{field::rho, c.rho, std::vector<PetscReal>(n, 0.0)};
      ref.ForPairs([&](PetscInt i, PetscInt j, Vec2, PetscReal, const PairGrads &g) {
        chk.rate[i] -= rho_n[i] * (c.m[j] / c.rho[j]) * Dot(0.5 * (c.v[j] + c.vp[j]) - 0.5 * (c.v[i] + c.vp[i]), g.si);
      });
      // out = rho_n + dt rate: compare the increment over rho_n, as the stage starts from rho_n.
      Check<PetscReal> chk_n{field::rho, rho_n, chk.rate};
      PetscCall(RunAndCompare(sim, c, rho_n, StageDensity, chk_n, nullptr, &ok, &err));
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
  test:
    suffix: corrected
    args: -gradient_correction -malloc_dump
  test:
    suffix: corrected_wendland
    args: -gradient_correction -wendland -malloc_dump
    output_file: output/test_stages_corrected.out
  test:
    suffix: corrected_drop_pair
    args: -gradient_correction -drop_pair -malloc_dump
  test:
    suffix: corrected_stray
    args: -gradient_correction -stray -malloc_dump
TEST*/
