// The low-velocity case's measurement (paper section 7.1): the peak x-wise tension in the target. A reduction over
// all ranks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/sampling.hpp"
#include "mcsph/swarm.hpp"
#include "low_velocity.hpp"

namespace mcsph {
namespace {
constexpr PetscInt kTarget = 1;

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
    for (const char *k :
         {"peak_tension_sigma_xx_GPa", "peak_tension_time_us", "peak_tension_x_mm", "peak_tension_particle_GPa"})
      not_measured[k] = "no tension in the target after 1 us yet";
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

} // namespace

PetscErrorCode LowVelocityMetricsCreate(Sim, const Scene &, Metrics **m)
{
  PetscFunctionBeginUser;
  *m = new LowVelocityMetrics;
  PetscFunctionReturn(0);
}
} // namespace mcsph
