// -mcsph_scene_measure resting_block: The resting block's stress against rho g depth. A reduction over all ranks.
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
// Resting block (body 0) on held ground under gravity g = (0, -g): the body-force step starts the block oscillating
// about its static state (nothing damps it), so sigma_yy is averaged over the second half of the run in depth bins two
// spacings wide and compared with the static -rho0 g depth; bins within three smoothing lengths of the top and bottom
// are left out. The error is the largest bin deviation over rho0 g H.
struct RestingBlockMetrics final : Metrics {
  PetscReal              top = 0, H = 0, rho0 = 0, g = 0, dx = 0, h = 0, t_from = 0;
  PetscInt               nbin = 0, samples = 0;
  std::vector<PetscReal> sum; // per bin: time sum of the bin mean of sigma_yy
  PetscErrorCode         Observe(Sim sim, PetscReal t) override
  {
    PetscInt               n;
    Field<Vec2>            x;
    Field<PetscReal>       p;
    Field<Stress>          S;
    Field<PetscInt>        body;
    std::vector<PetscReal> glob(2 * nbin);
    ExactSum               bins(2 * nbin); // the same on any number of ranks (reduce.hpp)
    PetscFunctionBeginUser;
    if (t < t_from) PetscFunctionReturn(0);
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      const PetscInt k = (PetscInt)std::floor((top - x[i].y) / (2.0 * dx));
      if (body[i] != 0 || k < 0 || k >= nbin) continue;
      bins.Add(2 * k, S.Value(i).yy - p[i]);
      bins.Add(2 * k + 1, 1.0);
    }
    PetscCall(bins.Reduce(sim->comm, glob.data()));
    for (PetscInt k = 0; k < nbin; k++)
      if (glob[2 * k + 1] > 0) sum[k] += glob[2 * k] / glob[2 * k + 1];
    samples++;
    PetscFunctionReturn(0);
  }
  PetscErrorCode Report(Sim, PetscReal, MetricList &out) override
  {
    PetscReal err = 0, mid = NAN;
    PetscFunctionBeginUser;
    for (PetscInt k = 0; k < nbin; k++) {
      const PetscReal d = (k + 0.5) * 2.0 * dx;
      if (d < 3.0 * h || d > H - 3.0 * h || !samples) continue;
      const PetscReal s = sum[k] / samples, ref = -rho0 * g * d;
      err = std::max(err, std::abs(s - ref) / (rho0 * g * H));
      if (k == nbin / 2) mid = s / ref;
    }
    out.push_back({"block_sigma_yy_error_rel", samples ? err : NAN});
    out.push_back({"block_sigma_yy_mid_ratio", mid});
    out.push_back({"block_samples", (PetscReal)samples});
    PetscFunctionReturn(0);
  }
  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({"block_samples", {(PetscReal)samples}});
    out.push_back({"block_sum", sum});
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    std::vector<PetscReal> a;
    PetscFunctionBeginUser;
    PetscCall(StateGet(comm, in, "block_samples", 1, a));
    samples = (PetscInt)a[0];
    PetscCall(StateGet(comm, in, "block_sum", nbin, sum));
    PetscFunctionReturn(0);
  }
};
} // namespace

PetscErrorCode MeasureCreate_RestingBlock(Sim sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  PetscCheck(sim->scheme.g.y < 0.0 && sim->scheme.g.x == 0.0, sim->comm, PETSC_ERR_ARG_WRONG,
             "-mcsph_scene_measure resting_block needs gravity along -y (-mcsph_gravity 0,-g)");
  auto     *bm   = new RestingBlockMetrics;
  PetscReal ymin = PETSC_MAX_REAL, ymax = PETSC_MIN_REAL;
  for (const Vec2 &p : sc.particles[0].x) {
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  bm->dx     = sc.bodies[0].dx;
  bm->h      = sim->scheme.hdx * bm->dx;
  bm->top    = ymax + 0.5 * bm->dx;
  bm->H      = ymax - ymin + bm->dx;
  bm->rho0   = sc.bodies[0].material.rho0();
  bm->g      = -sim->scheme.g.y;
  bm->nbin   = (PetscInt)std::ceil(bm->H / (2.0 * bm->dx));
  bm->t_from = 0.5 * sc.t_end;
  bm->sum.assign(bm->nbin, 0.0);
  *m = bm;
  PetscFunctionReturn(0);
}
} // namespace mcsph
