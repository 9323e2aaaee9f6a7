// -mcsph_scene_measure oscillating_plate: the oscillating plate's period against the thin-plate value
// (REFERENCE.md 4.1).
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
// Oscillating plate (REFERENCE.md 4.1): the tip's mean transverse displacement d(t) starts at zero moving up, so its
// k-th zero crossing is at k T/2; T = 2 t_k / k from the last crossing. Thin-plate reference
// omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875, with E and nu from the material's K = rho0 c0^2 and mu.
struct OscillatingPlateMetrics final : Metrics {
  std::vector<char>      tip; // by particle id
  PetscReal              y0 = 0, d_prev = 0, t_prev = 0, amp = 0, T_ref = 0;
  std::vector<PetscReal> crossings;

  PetscErrorCode TipY(Sim sim, PetscReal *y)
  {
    PetscInt          n;
    PetscReal         glob[2];
    ExactSum          sum(2); // the same on any number of ranks (reduce.hpp)
    Field<Vec2>       x;
    Field<PetscInt64> pid;
    PetscFunctionBeginUser;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++)
      if (tip[pid[i]]) {
        sum.Add(0, x[i].y);
        sum.Add(1, 1.0);
      }
    PetscCall(sum.Reduce(sim->comm, glob));
    *y = glob[0] / glob[1];
    PetscFunctionReturn(0);
  }
  PetscErrorCode Observe(Sim sim, PetscReal t) override
  {
    PetscReal y = 0.0;
    PetscFunctionBeginUser;
    PetscCall(TipY(sim, &y));
    const PetscReal d = y - y0;
    if (t_prev > 0.0 && ((d_prev > 0.0 && d <= 0.0) || (d_prev < 0.0 && d >= 0.0)))
      crossings.push_back(t_prev + (t - t_prev) * d_prev / (d_prev - d));
    amp    = std::max(amp, std::abs(d));
    d_prev = d;
    t_prev = t;
    PetscFunctionReturn(0);
  }
  PetscErrorCode Report(Sim, PetscReal, MetricList &out) override
  {
    PetscFunctionBeginUser;
    const PetscReal T = crossings.empty() ? NAN : 2.0 * crossings.back() / (PetscReal)crossings.size();
    for (const char *k : {"plate_period_s", "plate_period_error_rel"})
      not_measured[k] = "the tip has not crossed its rest position yet (no half period)";
    out.push_back({"plate_half_periods", (PetscReal)crossings.size()});
    out.push_back({"plate_period_s", T});
    out.push_back({"plate_period_thin_plate_s", T_ref});
    out.push_back({"plate_period_error_rel", T / T_ref - 1.0});
    out.push_back({"plate_tip_amplitude_m", amp});
    PetscFunctionReturn(0);
  }
  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({
      "plate_tip", {d_prev, t_prev, amp}
    });
    out.push_back({"plate_crossings", crossings});
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    PetscFunctionBeginUser;
    PetscCall(StateGetScalars(comm, in, "plate_tip", {&d_prev, &t_prev, &amp}));
    PetscCall(StateGet(comm, in, "plate_crossings", -1, crossings));
    PetscFunctionReturn(0);
  }
};

} // namespace

PetscErrorCode MeasureCreate_OscillatingPlate(Sim sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  const PetscInt       N    = sim->N0;
  auto                *om   = new OscillatingPlateMetrics;
  const BodyParticles &bp   = sc.particles[0];
  const Material      &mt   = sc.bodies[0].material;
  PetscReal            ymin = PETSC_MAX_REAL, ymax = PETSC_MIN_REAL, xmax = PETSC_MIN_REAL, ys = 0, cnt = 0;
  for (const Vec2 &p : bp.x) {
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
    xmax = std::max(xmax, p.x);
  }
  om->tip.assign(N, 0);
  for (size_t k = 0; k < bp.x.size(); k++)
    if (bp.x[k].x > xmax - 0.5 * sc.bodies[0].dx) { // body 0's ids come first
      om->tip[k] = 1;
      ys += bp.x[k].y;
      cnt += 1;
    }
  om->y0            = ys / cnt;
  const PetscReal K = mt.rho0() * mt.eos.mg.c0 * mt.eos.mg.c0, mu = mt.mu;
  const PetscReal E = 9.0 * K * mu / (3.0 * K + mu), nu = (3.0 * K - 2.0 * mu) / (2.0 * (3.0 * K + mu));
  const PetscReal Hp = ymax - ymin + sc.bodies[0].dx, k = 1.875 / sc.particles[0].cantilever_length;
  const PetscReal omega = std::sqrt(E * Hp * Hp * k * k * k * k / (12.0 * mt.rho0() * (1.0 - nu * nu)));
  PetscCheck(sc.particles[0].cantilever_length > 0, sim->comm, PETSC_ERR_ARG_WRONG,
             "-mcsph_scene_measure oscillating_plate needs body 0 with -mcsph_<body>_velocity_profile cantilever");
  om->T_ref = 2.0 * PETSC_PI / omega;
  *m        = om;
  PetscFunctionReturn(0);
}
} // namespace mcsph
