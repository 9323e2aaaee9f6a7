// -mcsph_scene_measure sod: the Sod tube's star state against the exact Riemann solution (REFERENCE.md 4.3).
// A reduction over all ranks.
#include <algorithm>
#include <cmath>
#include <numeric>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/neighbours.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
namespace {
// Exact Riemann problem of an ideal gas (Toro, Riemann Solvers, 3rd ed., section 4.3): p* by Newton on
// f_L(p) + f_R(p) + (u_R - u_L) = 0, then u*.
struct RiemannState {
  PetscReal rho, u, p;
};
static void ExactStar(const RiemannState &L, const RiemannState &R, PetscReal g, PetscReal *ps, PetscReal *us)
{
  auto f = [g](const RiemannState &K, PetscReal p, PetscReal *df) {
    const PetscReal c = std::sqrt(g * K.p / K.rho);
    if (p > K.p) { // shock
      const PetscReal A = 2.0 / ((g + 1.0) * K.rho), B = (g - 1.0) / (g + 1.0) * K.p, q = std::sqrt(A / (p + B));
      *df = q * (1.0 - 0.5 * (p - K.p) / (p + B));
      return (p - K.p) * q;
    }
    *df = 1.0 / (K.rho * c) * std::pow(p / K.p, -(g + 1.0) / (2.0 * g)); // rarefaction
    return 2.0 * c / (g - 1.0) * (std::pow(p / K.p, (g - 1.0) / (2.0 * g)) - 1.0);
  };
  PetscReal p = 0.5 * (L.p + R.p), dl, dr;
  for (int it = 0; it < 100; it++) {
    const PetscReal F = f(L, p, &dl) + f(R, p, &dr) + R.u - L.u, pn = std::max(1e-12 * p, p - F / (dl + dr));
    const bool      done = std::abs(pn - p) < 1e-14 * (pn + p);
    p                    = pn;
    if (done) break;
  }
  *ps = p;
  *us = 0.5 * (L.u + R.u) + 0.5 * (f(R, p, &dr) - f(L, p, &dl));
}

// Sod tube (REFERENCE.md 4.3): bodies 0 (left) and 1 (right) of an ideal gas, held walls beyond. At the end, bin
// means of p and v_x (bins two spacings wide) over the star region between the rarefaction tail and the shock,
// leaving out three smoothing lengths at each wave and around the contact: the star pressure and velocity are their
// means, the post-shock oscillation the largest bin deviation of p from the exact p*.
struct SodMetrics final : Metrics {
  RiemannState   Ls{}, Rs{};
  PetscReal      g = 1.4, x0 = 0, dx = 0, h = 0;
  PetscErrorCode Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode Save(StateList &) const override { return 0; } // measured at the end only
  PetscErrorCode Load(MPI_Comm, const StateList &) override { return 0; }
  PetscErrorCode Report(Sim sim, PetscReal t, MetricList &out) override
  {
    PetscReal ps, us;
    PetscFunctionBeginUser;
    ExactStar(Ls, Rs, g, &ps, &us);
    const PetscReal cl = std::sqrt(g * Ls.p / Ls.rho), csl = cl * std::pow(ps / Ls.p, (g - 1.0) / (2.0 * g));
    const PetscReal cr       = std::sqrt(g * Rs.p / Rs.rho),
                    S        = Rs.u + cr * std::sqrt((g + 1.0) / (2.0 * g) * ps / Rs.p + (g - 1.0) / (2.0 * g));
    const PetscReal        a = x0 + (us - csl) * t + 3.0 * h, b = x0 + S * t - 3.0 * h, xc = x0 + us * t;
    const PetscReal        w    = 2.0 * dx;
    const PetscInt         nbin = std::max((PetscInt)1, (PetscInt)std::ceil((b - a) / w));
    std::vector<PetscReal> glob(3 * nbin);
    ExactSum               bins(3 * nbin); // the same on any number of ranks (reduce.hpp)
    PetscInt               n;
    Field<Vec2>            x, v;
    Field<PetscReal>       p;
    Field<PetscInt>        body;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] > 1 || x[i].x < a || x[i].x >= b || std::abs(x[i].x - xc) < 3.0 * h) continue;
      const PetscInt k = std::min(nbin - 1, (PetscInt)((x[i].x - a) / w));
      bins.Add(3 * k, p[i]);
      bins.Add(3 * k + 1, v[i].x);
      bins.Add(3 * k + 2, 1.0);
    }
    PetscCall(bins.Reduce(sim->comm, glob.data()));
    PetscReal sp = 0, su = 0, cnt = 0, osc = 0;
    for (PetscInt k = 0; k < nbin; k++) {
      if (glob[3 * k + 2] == 0) continue;
      sp += glob[3 * k];
      su += glob[3 * k + 1];
      cnt += glob[3 * k + 2];
      osc = std::max(osc, std::abs(glob[3 * k] / glob[3 * k + 2] - ps) / ps);
    }
    out.push_back({"sod_p_star", cnt > 0 ? sp / cnt : NAN});
    out.push_back({"sod_p_star_exact", ps});
    out.push_back({"sod_p_star_error_rel", cnt > 0 ? sp / cnt / ps - 1.0 : NAN});
    out.push_back({"sod_u_star", cnt > 0 ? su / cnt : NAN});
    out.push_back({"sod_u_star_exact", us});
    out.push_back({"sod_u_star_error_rel", cnt > 0 ? su / cnt / us - 1.0 : NAN});
    out.push_back({"sod_oscillation_rel", cnt > 0 ? osc : NAN});
    PetscFunctionReturn(0);
  }
};

} // namespace

PetscErrorCode MeasureCreate_Sod(Sim sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  PetscCheck(sc.bodies.size() >= 2 && sc.bodies[0].material.eos.type == eos::Type::IdealGas &&
               sc.bodies[1].material.eos.type == eos::Type::IdealGas,
             sim->comm, PETSC_ERR_ARG_WRONG,
             "-mcsph_scene_measure sod needs bodies 0 (left) and 1 (right) of ideal gas");
  auto           *sm = new SodMetrics;
  const Material &ml = sc.bodies[0].material, &mr = sc.bodies[1].material;
  sm->g        = ml.eos.gas_gamma;
  sm->Ls       = {ml.rho0(), 0.0, eos::Pressure(ml.eos, ml.rho0(), sc.bodies[0].e_init)};
  sm->Rs       = {mr.rho0(), 0.0, eos::Pressure(mr.eos, mr.rho0(), sc.bodies[1].e_init)};
  sm->dx       = std::max(sc.bodies[0].dx, sc.bodies[1].dx);
  sm->h        = sim->scheme.hdx * sm->dx;
  PetscReal xr = PETSC_MAX_REAL;
  for (const Vec2 &p : sc.particles[1].x) xr = std::min(xr, p.x);
  sm->x0 = xr - 0.5 * sc.bodies[1].dx;
  *m     = sm;
  PetscFunctionReturn(0);
}
} // namespace mcsph
