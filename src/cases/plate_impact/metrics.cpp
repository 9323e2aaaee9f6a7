// The planar impact's measurements (REFERENCE.md section 3): wave speeds and plateaus from the target's
// column-averaged profile. Every measurement is a reduction over all ranks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/sampling.hpp"
#include "mcsph/swarm.hpp"
#include "plate_impact.hpp"

namespace mcsph {
namespace {
constexpr PetscInt kProjectile = 0, kTarget = 1;

// Wave speeds and plateaus of the planar impact, from the target's column-averaged profile (docs/metrics.md,
// "plate_impact").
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

  // Means over the elastic and plastic windows of the last profile (docs/metrics.md, "plate_impact") and the largest
  // stress behind the plastic front, whose excess over the plastic plateau is the overshoot (ringing behind the shock).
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
  [[nodiscard]] PetscReal PlateauOvershoot() const override
  {
    return sig.empty() || t_last < 0.4 * t_end ? NAN : Measure().overshoot;
  }

  PetscErrorCode Report(Sim sim, PetscReal, MetricList &out) override
  {
    PetscFunctionBeginUser;
    if (sig.empty()) PetscCall(Profile(sim)); // a run that took no step after contact
    const Plateaus m                     = Measure();
    not_measured["elastic_sigma_xx_GPa"] = "no elastic precursor apart from the plastic front (one wave: the shock "
                                           "overdrives it)";
    for (const char *k : {"elastic_speed_m_s", "plastic_speed_m_s"})
      not_measured[k] = "fewer than three samples of the front's position";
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
    PetscCheck(sig.empty() || (PetscInt)sig.size() == ncol, comm, PETSC_ERR_FILE_UNEXPECTED,
               "Restart: the checkpoint's plate_impact profile has %d columns, this setup %" PetscInt_FMT,
               (int)sig.size(), ncol);
    PetscCall(StateGet(comm, in, "plate_impact_xc", (PetscInt)sig.size(), xc));
    PetscCall(StateGet(comm, in, "plate_impact_rho", (PetscInt)sig.size(), rho));
    PetscCall(StateGet(comm, in, "plate_impact_u", (PetscInt)sig.size(), u));
    PetscCall(StateGetScalars(comm, in, "plate_impact_t_last", {&t_last}));
    PetscFunctionReturn(0);
  }
};

} // namespace

PetscErrorCode PlateImpactMetricsCreate(Sim sim, const Scene &sc, PetscReal contact_face, Metrics **m)
{
  PetscFunctionBeginUser;
  const PetscInt  N  = sim->N0;
  auto           *pm = new PlateImpactMetrics;
  const Material &mt = sc.bodies[kTarget].material;
  const PetscReal K  = mt.rho0() * mt.eos.mg.c0 * mt.eos.mg.c0;
  pm->dx             = sc.bodies[kTarget].dx;
  pm->h              = sim->scheme.hdx * pm->dx;
  pm->hel            = mt.mu > 0 ? (K + 4.0 * mt.mu / 3.0) * mt.Y0 / (2.0 * mt.mu) : 0.0;
  pm->t_end          = sim->t_stop;
  pm->col.assign(N, -1);
  const size_t np = sc.particles[kProjectile].x.size();
  for (size_t k = 0; k < sc.particles[kTarget].x.size(); k++) {
    const PetscInt c = (PetscInt)std::floor((sc.particles[kTarget].x[k].x - contact_face) / pm->dx);
    pm->col[np + k]  = c;
    pm->ncol         = std::max(pm->ncol, c + 1);
  }
  *m = pm;
  PetscFunctionReturn(0);
}
} // namespace mcsph
