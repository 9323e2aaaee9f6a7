// Case metrics (README "Metrics"): what the paper and REFERENCE.md measure, defined here and documented in the
// README. Every measurement is a reduction over all ranks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/sampling.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
namespace {
constexpr PetscInt kProjectile = 0, kTarget = 1;

// P1, P2, d_cra, L_extn, L_proj of the paper's Table 2 (definitions in the README).
struct HighVelocityMetrics final : Metrics {
  std::vector<char> centre; // by particle id: projectile particles initially within 2 dx of the disc's centre
  PetscReal         v0 = 0, dx = 0, T = 0, front = 0, x_com0 = 0;
  PetscReal         t_prev = -PETSC_MAX_REAL, p_prev = 0, P1 = NAN, P2 = PETSC_MAX_REAL, P2_all = PETSC_MAX_REAL, D = 0;
  PetscReal         t1 = 1.0e-6, t2a = 1.5e-6, t2b = 3.5e-6;

  PetscErrorCode CentrePressure(Sim sim, PetscReal *pc)
  {
    PetscInt          n;
    PetscReal         glob[2];
    ExactSum          sum(2);
    Field<PetscReal>  p;
    Field<PetscInt64> pid;
    PetscFunctionBeginUser;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++)
      if (centre[pid[i]]) {
        sum.Add(0, p[i]);
        sum.Add(1, 1.0);
      }
    PetscCall(sum.Reduce(sim->comm, glob));
    *pc = glob[1] > 0 ? glob[0] / glob[1] : NAN;
    PetscFunctionReturn(0);
  }

  PetscErrorCode Observe(Sim sim, PetscReal t) override
  {
    PetscFunctionBeginUser;
    if (std::isnan(P1) && t > t1 - 0.5e-6) {
      PetscReal pc = NAN;
      PetscCall(CentrePressure(sim, &pc));
      if (t >= t1 && t_prev > -PETSC_MAX_REAL) P1 = p_prev + (pc - p_prev) * (t1 - t_prev) / (t - t_prev);
      t_prev = t;
      p_prev = pc;
    }
    if (t >= t2a && t <= t2b) {
      std::vector<PetscReal> ps, support;
      PetscInt               n;
      PetscReal              lmin[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}, gmin[2];
      Field<PetscInt>        body;
      PetscCall(SmoothOverBody(sim, kProjectile, SmoothedQuantity::Pressure, ps, &support));
      PetscCall(ParticlesGetLocalSize(sim->particles, &n));
      PetscCall(body.Get(sim->particles->swarm, field::body));
      for (PetscInt i = 0; i < n; i++) {
        if (body[i] != kProjectile) continue;
        lmin[1] = std::min(lmin[1], ps[i]);
        // Free-flying fragments keep the pressure they left with: only particles with at least half a kernel
        // neighbourhood of projectile material count for the peak tension.
        if (support[i] >= 0.5) lmin[0] = std::min(lmin[0], ps[i]);
      }
      PetscCall(MPIU_Allreduce(lmin, gmin, 2, MPIU_REAL, MPI_MIN, sim->comm));
      P2     = std::min(P2, gmin[0]);
      P2_all = std::min(P2_all, gmin[1]);
    }
    PetscFunctionReturn(0);
  }

  PetscErrorCode Report(Sim sim, PetscReal, MetricList &out) override
  {
    PetscInt               n;
    Field<Vec2>            x, v;
    Field<PetscReal>       m;
    Field<PetscInt>        body;
    std::vector<PetscReal> ps, support;
    // Sums: [0] projectile mass, [1] its mass-weighted x, [2] bulk mass, [3] bulk mass-weighted x.
    // Maxima: [4] -min x, [5] max x over all projectile particles, [6] -min x, [7] max x over bulk particles on the
    // axis band, [8] -min x, [9] max x over all particles on the axis band. Minima: [10] hole top, [11] -hole bottom.
    PetscReal              loc[12] = {0, 0, 0, 0, PETSC_MIN_REAL, PETSC_MIN_REAL, PETSC_MIN_REAL, PETSC_MIN_REAL, PETSC_MIN_REAL, PETSC_MIN_REAL, PETSC_MAX_REAL, PETSC_MAX_REAL}, glob[12];
    ExactSum               sum(4); // the sums [0-3], the same on any number of ranks
    PetscFunctionBeginUser;
    // The projectile's body is its particles with at least half a kernel neighbourhood of projectile material; a
    // free-flying fragment (support below 1/2) is debris, not the projectile (the same rule as for P2).
    PetscCall(SmoothOverBody(sim, kProjectile, SmoothedQuantity::Pressure, ps, &support));
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(m.Get(sim->particles->swarm, field::m));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] == kProjectile) {
        const bool bulk = support[i] >= 0.5, axis = std::abs(x[i].y) < 0.05 * D;
        sum.Add(0, m[i]);
        sum.Add(1, m[i] * x[i].x);
        loc[4] = std::max(loc[4], -x[i].x);
        loc[5] = std::max(loc[5], x[i].x);
        if (bulk) {
          sum.Add(2, m[i]);
          sum.Add(3, m[i] * x[i].x);
        }
        if (axis) {
          loc[8] = std::max(loc[8], -x[i].x);
          loc[9] = std::max(loc[9], x[i].x);
        }
        if (axis && bulk) {
          loc[6] = std::max(loc[6], -x[i].x);
          loc[7] = std::max(loc[7], x[i].x);
        }
      } else if (x[i].x > front - T && x[i].x < front + 2.0 * T && std::abs(v[i].x) < 0.5 * v0) {
        // Plate material still in (a slab around) the plate, not debris carried with the projectile.
        if (x[i].y >= 0.0) loc[10] = std::min(loc[10], x[i].y);
        else loc[11] = std::min(loc[11], -x[i].y);
      }
    }
    PetscCall(sum.Reduce(sim->comm, glob));
    PetscCall(MPIU_Allreduce(loc + 4, glob + 4, 6, MPIU_REAL, MPI_MAX, sim->comm));
    PetscCall(MPIU_Allreduce(loc + 10, glob + 10, 2, MPIU_REAL, MPI_MIN, sim->comm));
    out.push_back({"P1_GPa", P1 * 1e-9});
    out.push_back({"P2_GPa", P2 < PETSC_MAX_REAL ? P2 * 1e-9 : NAN});
    out.push_back({"P2_all_particles_GPa", P2_all < PETSC_MAX_REAL ? P2_all * 1e-9 : NAN});
    out.push_back({"d_cra_cm", (glob[10] + glob[11]) * 100.0});
    out.push_back({"L_extn_cm", (glob[7] + glob[6]) * 100.0});
    out.push_back({"L_extn_axis_all_cm", (glob[9] + glob[8]) * 100.0});
    out.push_back({"L_extn_bbox_cm", (glob[5] + glob[4]) * 100.0});
    out.push_back({"L_proj_cm", (glob[3] / glob[2] - x_com0) * 100.0});
    out.push_back({"L_proj_all_cm", (glob[1] / glob[0] - x_com0) * 100.0});
    PetscFunctionReturn(0);
  }

  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({
      "high_velocity", {t_prev, p_prev, P1, P2, P2_all}
    });
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    PetscFunctionBeginUser;
    PetscCall(StateGetScalars(comm, in, "high_velocity", {&t_prev, &p_prev, &P1, &P2, &P2_all}));
    PetscFunctionReturn(0);
  }
};

// Peak x-wise tension in the target after the rear rarefaction crosses into it (paper section 7.1).
struct LowVelocityMetrics final : Metrics {
  PetscReal t_from = 1.0e-6, peak = PETSC_MIN_REAL, t_peak = NAN, x_peak = NAN;
  PetscReal peak_particle = PETSC_MIN_REAL; // the same without the kernel smoothing: the largest particle value

  PetscErrorCode Observe(Sim sim, PetscReal t) override
  {
    std::vector<PetscReal> sxx;
    PetscInt               n;
    Field<PetscInt>        body;
    Field<Vec2>            x;
    Field<PetscInt64>      pid;
    Field<PetscReal>       p;
    Field<Stress>          S;
    // [0] the smoothed peak, [1] the largest single-particle value (without the smoothing)
    PetscReal              lv[2] = {PETSC_MIN_REAL, PETSC_MIN_REAL}, gv[2], lx = PETSC_MAX_REAL, gx;
    PetscInt64             lp = INT64_MAX, gp;
    PetscFunctionBeginUser;
    if (t < t_from) PetscFunctionReturn(0);
    PetscCall(SmoothOverBody(sim, kTarget, SmoothedQuantity::SigmaXX, sxx));
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
    // The peak particle, ties to the smallest id: the same particle whatever the rank layout.
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] != kTarget) continue;
      if (sxx[i] > lv[0] || (sxx[i] == lv[0] && pid[i] < lp)) {
        lv[0] = sxx[i];
        lp    = pid[i];
      }
      lv[1] = std::max(lv[1], S.Value(i).xx - p[i]);
    }
    PetscCall(MPIU_Allreduce(lv, gv, 2, MPIU_REAL, MPI_MAX, sim->comm));
    if (lv[0] != gv[0]) lp = INT64_MAX;
    PetscCallMPI(MPI_Allreduce(&lp, &gp, 1, MPIU_INT64, MPI_MIN, sim->comm));
    for (PetscInt i = 0; i < n; i++)
      if (pid[i] == gp) lx = x[i].x;
    PetscCall(MPIU_Allreduce(&lx, &gx, 1, MPIU_REAL, MPI_MIN, sim->comm));
    peak_particle = std::max(peak_particle, gv[1]);
    if (gv[0] > peak) {
      peak   = gv[0];
      t_peak = t;
      x_peak = gx;
    }
    PetscFunctionReturn(0);
  }

  PetscErrorCode Report(Sim, PetscReal, MetricList &out) override
  {
    PetscFunctionBeginUser;
    out.push_back({"peak_tension_sigma_xx_GPa", peak > PETSC_MIN_REAL ? peak * 1e-9 : NAN});
    out.push_back({"peak_tension_time_us", t_peak * 1e6});
    out.push_back({"peak_tension_x_mm", x_peak * 1e3});
    out.push_back({"peak_tension_particle_GPa", peak_particle > PETSC_MIN_REAL ? peak_particle * 1e-9 : NAN});
    PetscFunctionReturn(0);
  }

  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({
      "low_velocity", {peak, t_peak, x_peak, peak_particle}
    });
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    PetscFunctionBeginUser;
    PetscCall(StateGetScalars(comm, in, "low_velocity", {&peak, &t_peak, &x_peak, &peak_particle}));
    PetscFunctionReturn(0);
  }
};

// Wave speeds and plateaus of the planar impact, from the target's column-averaged profile (README "Metrics").
struct PlateImpactMetrics final : Metrics {
  std::vector<PetscInt>  col; // by particle id: target column, -1 for the flyer
  PetscInt               ncol = 0;
  PetscReal              dx = 0, h = 0, hel = 0, t_end = 0, v0 = 0;
  std::vector<PetscReal> t_s, xe_s, xp_s;
  std::vector<PetscReal> sig, xc, rho, u; // last profile
  PetscReal              t_last = 0;      // time of the last profile

  PetscErrorCode Profile(Sim sim)
  {
    PetscInt               n;
    std::vector<PetscReal> glob(5 * ncol);
    ExactSum               sum(5 * ncol); // column sums, the same on any number of ranks
    Field<Vec2>            x, v;
    Field<PetscReal>       p, r;
    Field<Stress>          S;
    Field<PetscInt64>      pid;
    PetscFunctionBeginUser;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(r.Get(sim->particles->swarm, field::rho));
    PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++) {
      const PetscInt c = col[pid[i]];
      if (c < 0) continue;
      sum.Add(5 * c + 0, p[i] - S.Value(i).xx); // compression positive
      sum.Add(5 * c + 1, x[i].x);
      sum.Add(5 * c + 2, r[i]);
      sum.Add(5 * c + 3, v[i].x);
      sum.Add(5 * c + 4, 1.0);
    }
    PetscCall(sum.Reduce(sim->comm, glob.data()));
    sig.resize(ncol);
    xc.resize(ncol);
    rho.resize(ncol);
    u.resize(ncol);
    for (PetscInt c = 0; c < ncol; c++) {
      const PetscReal k = glob[5 * c + 4] > 0 ? glob[5 * c + 4] : 1.0;
      sig[c]            = glob[5 * c + 0] / k;
      xc[c]             = glob[5 * c + 1] / k;
      rho[c]            = glob[5 * c + 2] / k;
      u[c]              = glob[5 * c + 3] / k;
    }
    PetscFunctionReturn(0);
  }

  // Position where the profile, scanned from the free end, first reaches thr (linear between columns); NaN if never.
  [[nodiscard]] PetscReal Front(PetscReal thr) const
  {
    for (PetscInt c = ncol - 1; c > 0; c--)
      if (sig[c - 1] >= thr) {
        const PetscReal s0 = sig[c - 1], s1 = sig[c];
        return xc[c - 1] + (xc[c] - xc[c - 1]) * (s0 - thr) / (s0 - s1 > 0 ? s0 - s1 : 1.0);
      }
    return NAN;
  }

  PetscErrorCode Observe(Sim sim, PetscReal t) override
  {
    PetscFunctionBeginUser;
    if (t <= 0.0) PetscFunctionReturn(0);
    PetscCall(Profile(sim));
    t_last             = t;
    const PetscReal xe = Front(0.5 * hel), xp = Front(2.0 * hel);
    // Stop sampling the fronts once the precursor is within 4 columns of the free end (reflection).
    if (std::isfinite(xe) && std::isfinite(xp) && xe < xc[ncol - 1] - 4 * dx) {
      t_s.push_back(t);
      xe_s.push_back(xe);
      xp_s.push_back(xp);
    }
    PetscFunctionReturn(0);
  }

  [[nodiscard]] PetscReal Speed(const std::vector<PetscReal> &xs) const
  {
    PetscReal st = 0, sx = 0, stt = 0, stx = 0, k = 0;
    for (size_t s = 0; s < t_s.size(); s++) {
      if (t_s[s] < 0.4 * t_end) continue;
      st += t_s[s];
      sx += xs[s];
      stt += t_s[s] * t_s[s];
      stx += t_s[s] * xs[s];
      k += 1;
    }
    if (k < 3) return NAN;
    return (k * stx - st * sx) / (k * stt - st * st);
  }

  // Means over the elastic and plastic windows of the last profile (README "Metrics") and the largest stress
  // behind the plastic front, whose excess over the plastic plateau is the overshoot (ringing behind the shock).
  struct Plateaus {
    PetscReal elastic = NAN, plastic = NAN, rho = NAN, u = NAN, overshoot = NAN;
  };
  [[nodiscard]] Plateaus Measure() const
  {
    Plateaus        r;
    const PetscReal xe = Front(0.5 * hel), xp = Front(2.0 * hel), xi = xc[0];
    PetscReal       se = 0, ke = 0, sp = 0, rp = 0, up = 0, kp = 0, peak = PETSC_MIN_REAL;
    for (PetscInt c = 0; c < ncol; c++) {
      if (xc[c] > xp + 3 * h && xc[c] < xe - 3 * h) {
        se += sig[c];
        ke += 1;
      }
      if (xc[c] > xi + 0.3 * (xp - xi) && xc[c] < xp - 0.15 * (xp - xi)) {
        sp += sig[c];
        rp += rho[c];
        up += u[c];
        kp += 1;
      }
      if (xc[c] > xi + 0.3 * (xp - xi) && xc[c] < xe) peak = std::max(peak, sig[c]);
    }
    if (ke > 0) r.elastic = se / ke;
    if (kp > 0) {
      r.plastic   = sp / kp;
      r.rho       = rp / kp;
      r.u         = up / kp;
      r.overshoot = peak / r.plastic - 1.0;
    }
    return r;
  }

  // Reported once the plateau has formed: from 0.4 t_end, the window of the speed fit.
  [[nodiscard]] PetscReal PlateauOvershoot() const override { return sig.empty() || t_last < 0.4 * t_end ? NAN : Measure().overshoot; }

  PetscErrorCode Report(Sim sim, PetscReal, MetricList &out) override
  {
    PetscFunctionBeginUser;
    if (sig.empty()) PetscCall(Profile(sim)); // a run that took no step after contact
    const Plateaus m = Measure();
    out.push_back({"elastic_speed_m_s", Speed(xe_s)});
    out.push_back({"elastic_sigma_xx_GPa", m.elastic * 1e-9});
    out.push_back({"plastic_speed_m_s", Speed(xp_s)});
    out.push_back({"plastic_sigma_xx_GPa", m.plastic * 1e-9});
    out.push_back({"plastic_rho_kg_m3", m.rho});
    out.push_back({"plastic_u_m_s", m.u});
    out.push_back({"overshoot_rel", m.overshoot});
    PetscFunctionReturn(0);
  }

  // The front samples and the last profile (Report reads it; a restart at the end takes no further step).
  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({"plate_impact_t", t_s});
    out.push_back({"plate_impact_xe", xe_s});
    out.push_back({"plate_impact_xp", xp_s});
    out.push_back({"plate_impact_sig", sig});
    out.push_back({"plate_impact_xc", xc});
    out.push_back({"plate_impact_rho", rho});
    out.push_back({"plate_impact_u", u});
    out.push_back({"plate_impact_t_last", {t_last}});
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    PetscFunctionBeginUser;
    PetscCall(StateGet(comm, in, "plate_impact_t", -1, t_s));
    PetscCall(StateGet(comm, in, "plate_impact_xe", (PetscInt)t_s.size(), xe_s));
    PetscCall(StateGet(comm, in, "plate_impact_xp", (PetscInt)t_s.size(), xp_s));
    PetscCall(StateGet(comm, in, "plate_impact_sig", -1, sig));
    PetscCheck(sig.empty() || (PetscInt)sig.size() == ncol, comm, PETSC_ERR_FILE_UNEXPECTED, "Restart: the checkpoint's plate_impact profile has %d columns, this setup %" PetscInt_FMT, (int)sig.size(), ncol);
    PetscCall(StateGet(comm, in, "plate_impact_xc", (PetscInt)sig.size(), xc));
    PetscCall(StateGet(comm, in, "plate_impact_rho", (PetscInt)sig.size(), rho));
    PetscCall(StateGet(comm, in, "plate_impact_u", (PetscInt)sig.size(), u));
    PetscCall(StateGetScalars(comm, in, "plate_impact_t_last", {&t_last}));
    PetscFunctionReturn(0);
  }
};

struct NoMetrics final : Metrics {
  PetscErrorCode Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode Report(Sim, PetscReal, MetricList &) override { return 0; }
  PetscErrorCode Save(StateList &) const override { return 0; }
  PetscErrorCode Load(MPI_Comm, const StateList &) override { return 0; }
};
} // namespace

PetscErrorCode SceneMetricsCreate(Sim sim, const Scene &sc, Metrics **m); // scene_metrics.cpp

PetscErrorCode MetricsCreate(Sim sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  const PetscInt N = sim->N0;
  if (sim->case_name == "scene") {
    PetscCall(SceneMetricsCreate(sim, sc, m));
    if (!*m) *m = new NoMetrics;
  } else if (sim->case_name == "high_velocity") {
    auto *hv  = new HighVelocityMetrics;
    hv->v0    = std::sqrt(Norm2(sc.bodies[kProjectile].v0));
    hv->dx    = sc.bodies[kProjectile].dx;
    hv->T     = sc.plate_thickness;
    hv->front = sc.plate_front;
    hv->D     = sc.projectile_diameter;
    hv->centre.assign(N, 0);
    PetscReal mass = 0, mx = 0;
    for (size_t k = 0; k < sc.particles[kProjectile].x.size(); k++) {
      const Vec2 p = sc.particles[kProjectile].x[k];
      if (Norm2(p - sc.projectile_centre) < 4.0 * hv->dx * hv->dx) hv->centre[k] = 1; // projectile ids come first
      mass += sc.particles[kProjectile].dx[k] * sc.particles[kProjectile].dx[k];
      mx += sc.particles[kProjectile].dx[k] * sc.particles[kProjectile].dx[k] * p.x;
    }
    hv->x_com0 = mx / mass;
    *m         = hv;
  } else if (sim->case_name == "low_velocity") {
    *m = new LowVelocityMetrics;
  } else if (sim->case_name == "plate_impact") {
    auto           *pm = new PlateImpactMetrics;
    const Material &mt = sc.bodies[kTarget].material;
    const PetscReal K  = mt.rho0() * mt.eos.mg.c0 * mt.eos.mg.c0;
    pm->dx             = sc.bodies[kTarget].dx;
    pm->h              = sim->scheme.hdx * pm->dx;
    pm->hel            = mt.mu > 0 ? (K + 4.0 * mt.mu / 3.0) * mt.Y0 / (2.0 * mt.mu) : 0.0;
    pm->t_end          = sim->t_end;
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-ts_max_time", &pm->t_end, NULL));
    pm->col.assign(N, -1);
    const size_t np = sc.particles[kProjectile].x.size();
    for (size_t k = 0; k < sc.particles[kTarget].x.size(); k++) {
      const PetscInt c = (PetscInt)std::floor((sc.particles[kTarget].x[k].x - sc.contact_face) / pm->dx);
      pm->col[np + k]  = c;
      pm->ncol         = std::max(pm->ncol, c + 1);
    }
    *m = pm;
  } else *m = new NoMetrics;
  PetscFunctionReturn(0);
}

PetscErrorCode StateGet(MPI_Comm comm, const StateList &in, const char name[], PetscInt n, std::vector<PetscReal> &v)
{
  PetscFunctionBeginUser;
  for (const auto &e : in)
    if (e.first == name) {
      PetscCheck(n < 0 || (PetscInt)e.second.size() == n, comm, PETSC_ERR_FILE_UNEXPECTED, "Restart: monitor state '%s' has %d values, expected %" PetscInt_FMT, name, (int)e.second.size(), n);
      v = e.second;
      PetscFunctionReturn(0);
    }
  SETERRQ(comm, PETSC_ERR_FILE_UNEXPECTED, "Restart: the checkpoint has no monitor state '%s' (written by another case or version?)", name);
}

PetscErrorCode StateGetScalars(MPI_Comm comm, const StateList &in, const char name[], std::initializer_list<PetscReal *> dst)
{
  std::vector<PetscReal> v;
  PetscFunctionBeginUser;
  PetscCall(StateGet(comm, in, name, (PetscInt)dst.size(), v));
  size_t k = 0;
  for (PetscReal *d : dst) *d = v[k++];
  PetscFunctionReturn(0);
}

PetscErrorCode MetricsDestroy(Metrics **m)
{
  PetscFunctionBeginUser;
  delete *m;
  *m = nullptr;
  PetscFunctionReturn(0);
}
} // namespace mcsph
