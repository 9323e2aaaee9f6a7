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

// Sod tube (REFERENCE.md 4.3): bodies 0 (left) and 1 (right) of an ideal gas, held walls beyond. Each gas is
// judged on its own star plateau, so that two wrong plateaus cannot average into a right one: the left gas between
// the rarefaction tail and the contact, the right gas between the contact and the shock (the exact wave positions at
// t, three smoothing lengths left out at each), each particle counted with its own body. Pressure must be
// continuous across the contact, density not: the jump of the two plateaus' pressures is reported against p*. The
// post-shock ringing of a scheme without artificial viscosity is the largest deviation from p* of the plateau's bin
// means (bins two spacings wide). The contact is where the two gases meet (between the rightmost left-gas and the
// leftmost right-gas particle), the shock the first bin ahead of the contact whose mean p is below (p* + p_R)/2.
struct SodMetrics final : Metrics {
  RiemannState   Ls{}, Rs{};
  PetscReal      g = 1.4, x0 = 0, dx = 0, h = 0;
  PetscErrorCode Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode Save(StateList &) const override { return 0; } // measured at the end only
  PetscErrorCode Load(MPI_Comm, const StateList &) override { return 0; }

  struct Plateau {
    PetscReal p = NAN, rho = NAN, u = NAN, osc = NAN, count = 0;
  };
  // Bin sums (p, rho, u, count; four per bin, bins w wide from a) of the particles of body body_id with a <= x < b,
  // over all ranks.
  static PetscErrorCode Bins(Sim sim, PetscInt body_id, PetscReal a, PetscReal b, PetscReal w,
                             std::vector<PetscReal> &glob)
  {
    const PetscInt   nbin = std::max((PetscInt)1, (PetscInt)std::ceil((b - a) / w));
    ExactSum         bins(4 * nbin); // the same on any number of ranks (reduce.hpp)
    PetscInt         n;
    Field<Vec2>      x, v;
    Field<PetscReal> p, rho;
    Field<PetscInt>  body;
    PetscFunctionBeginUser;
    glob.assign(4 * nbin, 0.0);
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(rho.Get(sim->particles->swarm, field::rho));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] != body_id || !(x[i].x >= a && x[i].x < b)) continue;
      const PetscInt k = std::min(nbin - 1, (PetscInt)((x[i].x - a) / w));
      bins.Add(4 * k, p[i]);
      bins.Add(4 * k + 1, rho[i]);
      bins.Add(4 * k + 2, v[i].x);
      bins.Add(4 * k + 3, 1.0);
    }
    PetscCall(bins.Reduce(sim->comm, glob.data()));
    PetscFunctionReturn(0);
  }
  // The plateau of those bins: means over their particles, and the largest deviation of a bin's mean p from ps.
  static Plateau PlateauOf(const std::vector<PetscReal> &glob, PetscReal ps)
  {
    PetscReal sp = 0, sr = 0, su = 0, cnt = 0, osc = 0;
    for (size_t k = 0; 4 * k < glob.size(); k++) {
      if (glob[4 * k + 3] == 0) continue;
      sp += glob[4 * k];
      sr += glob[4 * k + 1];
      su += glob[4 * k + 2];
      cnt += glob[4 * k + 3];
      osc = std::max(osc, std::abs(glob[4 * k] / glob[4 * k + 3] - ps) / ps);
    }
    Plateau out;
    if (cnt > 0) out = {sp / cnt, sr / cnt, su / cnt, osc, cnt};
    return out;
  }

  PetscErrorCode Report(Sim sim, PetscReal t, MetricList &out) override
  {
    PetscReal ps, us;
    PetscFunctionBeginUser;
    ExactStar(Ls, Rs, g, &ps, &us);
    const PetscReal cl = std::sqrt(g * Ls.p / Ls.rho), csl = cl * std::pow(ps / Ls.p, (g - 1.0) / (2.0 * g));
    const PetscReal cr = std::sqrt(g * Rs.p / Rs.rho),
                    S  = Rs.u + cr * std::sqrt((g + 1.0) / (2.0 * g) * ps / Rs.p + (g - 1.0) / (2.0 * g));
    // Exact star densities: the left gas isentropic, the right across the shock (Toro, section 4.2).
    const PetscReal rl = Ls.rho * std::pow(ps / Ls.p, 1.0 / g), q = (g - 1.0) / (g + 1.0),
                    rr        = Rs.rho * (ps / Rs.p + q) / (q * ps / Rs.p + 1.0);
    const PetscReal        xt = x0 + (us - csl) * t, xc = x0 + us * t, xs = x0 + S * t, w = 2.0 * dx;
    std::vector<PetscReal> bins;
    PetscCall(Bins(sim, 0, xt + 3.0 * h, xc - 3.0 * h, w, bins));
    const Plateau L = PlateauOf(bins, ps);
    PetscCall(Bins(sim, 1, xc + 3.0 * h, xs - 3.0 * h, w, bins));
    const Plateau R = PlateauOf(bins, ps);

    // The contact: between the rightmost particle of the left gas and the leftmost of the right gas.
    PetscInt        n;
    PetscReal       ext[2] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL}, gext[2]; // max x of left, -min x of right
    Field<Vec2>     x;
    Field<PetscInt> body;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] == 0) ext[0] = std::max(ext[0], x[i].x);
      if (body[i] == 1) ext[1] = std::max(ext[1], -x[i].x);
    }
    PetscCall(x.Restore());
    PetscCall(body.Restore());
    PetscCallMPI(MPI_Allreduce(ext, gext, 2, MPIU_REAL, MPI_MAX, sim->comm));
    const PetscReal contact = 0.5 * (gext[0] - gext[1]);
    // The shock: the first bin of the right gas ahead of the contact whose mean pressure is below (p* + p_R)/2.
    PetscReal       shock   = NAN;
    {
      const PetscReal lo = contact, hi = x0 + 2.0 * S * t + 6.0 * h, half = 0.5 * (ps + Rs.p);
      PetscCall(Bins(sim, 1, lo, hi, w, bins));
      for (size_t k = 0; 4 * k < bins.size(); k++)
        if (bins[4 * k + 3] > 0 && bins[4 * k] / bins[4 * k + 3] < half) {
          shock = lo + k * w;
          break;
        }
    }
    const PetscReal u = (L.count + R.count) > 0
      ? ((std::isnan(L.u) ? 0.0 : L.u * L.count) + (std::isnan(R.u) ? 0.0 : R.u * R.count)) / (L.count + R.count)
      : NAN;
    for (const char *k : {"sod_p_left", "sod_p_left_error_rel", "sod_rho_left", "sod_rho_left_error_rel", "sod_u_left",
                          "sod_oscillation_left_rel", "sod_contact_p_jump_rel", "sod_u_star", "sod_u_star_error_rel"})
      not_measured[k] = "the rarefaction tail and the contact are not six smoothing lengths apart yet";
    for (const char *k : {"sod_p_right", "sod_p_right_error_rel", "sod_rho_right", "sod_rho_right_error_rel",
                          "sod_u_right", "sod_oscillation_right_rel"})
      not_measured[k] = "the contact and the shock are not six smoothing lengths apart yet";
    not_measured["sod_shock_x"] = "no shocked bin ahead of the contact";
    out.push_back({"sod_p_star_exact", ps});
    out.push_back({"sod_u_star_exact", us});
    out.push_back({"sod_p_left", L.p});
    out.push_back({"sod_p_left_error_rel", L.p / ps - 1.0});
    out.push_back({"sod_p_right", R.p});
    out.push_back({"sod_p_right_error_rel", R.p / ps - 1.0});
    out.push_back({"sod_contact_p_jump_rel", (L.p - R.p) / ps});
    out.push_back({"sod_rho_left", L.rho});
    out.push_back({"sod_rho_left_exact", rl});
    out.push_back({"sod_rho_left_error_rel", L.rho / rl - 1.0});
    out.push_back({"sod_rho_right", R.rho});
    out.push_back({"sod_rho_right_exact", rr});
    out.push_back({"sod_rho_right_error_rel", R.rho / rr - 1.0});
    out.push_back({"sod_u_left", L.u});
    out.push_back({"sod_u_right", R.u});
    out.push_back({"sod_u_star", u});
    out.push_back({"sod_u_star_error_rel", u / us - 1.0});
    out.push_back({"sod_contact_x", contact});
    out.push_back({"sod_contact_x_exact", xc});
    out.push_back({"sod_shock_x", shock});
    out.push_back({"sod_shock_x_exact", xs});
    out.push_back({"sod_oscillation_left_rel", L.osc});
    out.push_back({"sod_oscillation_right_rel", R.osc});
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
