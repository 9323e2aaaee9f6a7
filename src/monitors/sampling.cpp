// SPH interpolation used by gauges and metrics: Shepard-normalised kernel sums, at a point (Eq. 4 normalised) or
// at every particle of one body over its pair list.
#include <cmath>
#include "mcsph/monitor.hpp"
#include "mcsph/sampling.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/kernels/kernel.hpp"

namespace mcsph {
PetscErrorCode SampleAtPoint(Sim sim, Vec2 xs, PetscInt b, PointSample *out)
{
  PetscInt         n;
  PetscReal        loc[6] = {0, 0, 0, 0, 0, 0}, glob[6];
  Field<Vec2>      x, v;
  Field<PetscReal> m, rho, p, h;
  Field<Stress>    S;
  Field<PetscInt>  body;

  PetscFunctionBeginUser;
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(p.Get(sim->swarm, field::p));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(S.GetOptional(sim->swarm, field::S, sim->pipeline.has_S));
  PetscCall(body.Get(sim->swarm, field::body));
  for (PetscInt j = 0; j < n; j++) {
    if (b >= 0 && body[j] != b) continue;
    const PetscReal r = std::sqrt(Norm2(sim->domain.Separation(xs, x[j])));
    if (r >= kernel::kSupport * h[j]) continue;
    const PetscReal w = m[j] / rho[j] * KernelW(sim->scheme.kernel, r, h[j]);
    loc[0] += w * p[j];
    loc[1] += w * rho[j];
    loc[2] += w * v[j].x;
    loc[3] += w * v[j].y;
    loc[4] += w * (S.Value(j).xx - p[j]);
    loc[5] += w;
  }
  PetscCall(body.Restore());
  PetscCall(S.Restore());
  PetscCall(h.Restore());
  PetscCall(p.Restore());
  PetscCall(rho.Restore());
  PetscCall(m.Restore());
  PetscCall(v.Restore());
  PetscCall(x.Restore());
  PetscCall(MPIU_Allreduce(loc, glob, 6, MPIU_REAL, MPI_SUM, sim->comm));
  const PetscReal wsum = glob[5] > 0.0 ? glob[5] : 1.0;
  *out                 = {glob[0] / wsum, glob[1] / wsum, glob[2] / wsum, glob[3] / wsum, glob[4] / wsum, glob[5]};
  PetscFunctionReturn(0);
}

PetscErrorCode SmoothOverBody(Sim sim, PetscInt b, SmoothedQuantity q, std::vector<PetscReal> &out, std::vector<PetscReal> *support)
{
  PetscInt               n;
  Field<Vec2>            x;
  Field<PetscReal>       m, rho, p, h;
  Field<Stress>          S;
  Field<PetscInt>        body;
  std::vector<PetscReal> num, den;

  PetscFunctionBeginUser;
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(p.Get(sim->swarm, field::p));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(S.GetOptional(sim->swarm, field::S, sim->pipeline.has_S));
  PetscCall(body.Get(sim->swarm, field::body));
  auto value = [&](PetscInt i) { return q == SmoothedQuantity::Pressure ? p[i] : S.Value(i).xx - p[i]; };
  num.assign(n, 0.0);
  den.assign(n, 0.0);
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal w = m[i] / rho[i] * KernelW(sim->scheme.kernel, 0.0, h[i]);
    num[i]            = w * value(i);
    den[i]            = w;
  }
  const PairList &pl = sim->pairs;
  for (size_t k = 0; k < pl.i.size(); k++) {
    const PetscInt i = pl.i[k], j = pl.j[k];
    if (body[i] != b || body[j] != b) continue;
    const PetscReal r = std::sqrt(Norm2(sim->domain.Separation(x[i], x[j])));
    const PetscReal W = KernelW(sim->scheme.kernel, r, 0.5 * (h[i] + h[j]));
    if (W == 0.0) continue;
    num[i] += m[j] / rho[j] * W * value(j);
    den[i] += m[j] / rho[j] * W;
    num[j] += m[i] / rho[i] * W * value(i);
    den[j] += m[i] / rho[i] * W;
  }
  out.assign(n, 0.0);
  for (PetscInt i = 0; i < n; i++) out[i] = body[i] == b ? num[i] / den[i] : 0.0;
  if (support) *support = den;
  PetscCall(body.Restore());
  PetscCall(S.Restore());
  PetscCall(h.Restore());
  PetscCall(p.Restore());
  PetscCall(rho.Restore());
  PetscCall(m.Restore());
  PetscCall(x.Restore());
  PetscFunctionReturn(0);
}
} // namespace mcsph
