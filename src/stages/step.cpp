// One MCSPH step in the paper's order (section 5): neighbours and geometry, body force (Eq. 22), deviatoric
// stress and r* (Eq. 23), continuity (Eq. 24), EOS (Eqs. 30-32), pressure correction (Eq. 25.1-25.2), trapezoidal
// positions (Eq. 25.3), energy with sigma = S - P I (Eqs. 19, 26), Jaumann update (Eqs. 27-29), von Mises limit
// (Eqs. 33-35), finiteness check, migration.
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
static PetscErrorCode UpdateNeighbours(Sim sim, PetscInt n, const Vec2 *x, const PetscReal *h, PetscBool force, PetscBool *rebuilt)
{
  PetscFunctionBeginUser;
  *rebuilt = PETSC_FALSE;
  if (force || PairListStale(sim->domain, sim->pairs, n, x)) {
    *rebuilt = PETSC_TRUE;
    PetscCall(PetscLogEventBegin(MCSPH_Neighbours, 0, 0, 0, 0));
    PetscCall(CellListBuild(sim->domain, n, x, sim->cells));
    PetscCall(PairListBuild(sim->domain, sim->cells, n, x, h, sim->pairs.skin, sim->pairs));
    PetscCall(PetscLogEventEnd(MCSPH_Neighbours, 0, 0, 0, 0));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SimBuildNeighbours(Sim sim)
{
  PetscInt         n;
  PetscBool        rebuilt;
  Field<Vec2>      x;
  Field<PetscReal> h;

  PetscFunctionBeginUser;
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(UpdateNeighbours(sim, n, x.data, h.data, PETSC_TRUE, &rebuilt));
  PetscCall(h.Restore());
  PetscCall(x.Restore());
  PetscFunctionReturn(0);
}

PetscErrorCode SimStep(Sim sim, PetscReal t, PetscReal dt, PetscBool *ok)
{
  PetscInt  n;
  PetscBool reordered, rebuilt;
  Scratch  &s = sim->scratch;

  PetscFunctionBeginUser;
  // A monitor that found the run diverged (the stability bound on the energy error) leaves its message here: end the
  // solve as for a non-finite value, before the step (TSSolve resets a reason set from a monitor).
  if (sim->diverged_msg[0]) {
    *ok = PETSC_FALSE;
    PetscFunctionReturn(0);
  }
  PetscCall(SwarmGetLocalSize(sim, &n));
  s.acc.resize(n);
  s.divv.resize(n);
  s.dedt.resize(n);
  s.L.resize(n);
  s.xstart.resize(n);
  s.rho_n.resize(n);
  s.vol.resize(n);
  s.pr.resize(n);
  s.Sr_n.resize(n);
  if (sim->scheme.artificial_stress > 0.0) s.R.resize(n);
  {
    Field<Vec2>      x, v, vp;
    Field<PetscReal> h, rho;
    PetscCall(x.Get(sim->swarm, field::x));
    PetscCall(v.Get(sim->swarm, field::v));
    PetscCall(vp.Get(sim->swarm, field::v_prev));
    PetscCall(h.Get(sim->swarm, field::h));
    PetscCall(rho.Get(sim->swarm, field::rho));
    PetscCall(UpdateNeighbours(sim, n, x.data, h.data, PETSC_FALSE, &rebuilt));
    PetscCall(PetscLogEventBegin(MCSPH_Geometry, 0, 0, 0, 0));
    PetscCall(PairGeometryCompute(sim->domain, sim->pairs, x.data, h.data, sim->geom_n));
    PetscCall(PetscLogEventEnd(MCSPH_Geometry, 0, 0, 0, 0));
    for (PetscInt i = 0; i < n; i++) {
      s.xstart[i] = x[i];
      vp[i]       = v[i];
      s.rho_n[i]  = rho[i];
    }
    PetscCall(rho.Restore());
    PetscCall(h.Restore());
    PetscCall(vp.Restore());
    PetscCall(v.Restore());
    PetscCall(x.Restore());
  }
  PetscCall(StageBodyForce(sim, dt));
  PetscCall(StageArtificialStress(sim, dt));
  PetscCall(StageDeviatoric(sim, dt));
  if (sim->scheme.predicted_geometry) {
    Field<Vec2>      xs;
    Field<PetscReal> h;
    PetscCall(xs.Get(sim->swarm, field::x_star));
    PetscCall(h.Get(sim->swarm, field::h));
    // r* is one step's motion from r(t - dt): the pairs interacting there are those of r(t - dt) up to pairs
    // entering the support within the step, whose kernel gradient is negligible (PairGeometryUpdate).
    PetscCall(PetscLogEventBegin(MCSPH_Geometry, 0, 0, 0, 0));
    PetscCall(PairGeometryUpdate(sim->domain, sim->geom_n, xs.data, h.data, sim->geom_star));
    PetscCall(PetscLogEventEnd(MCSPH_Geometry, 0, 0, 0, 0));
    PetscCall(h.Restore());
    PetscCall(xs.Restore());
  }
  PetscCall(StageContinuity(sim, dt));
  PetscCall(StageEOS(sim));
  PetscCall(StagePressureCorrection(sim, dt));
  PetscCall(StageArtificialViscosity(sim, dt));
  PetscCall(StagePositionUpdate(sim, dt));
  PetscCall(StageEnergy(sim, dt));
  PetscCall(StageJaumann(sim, dt));
  PetscCall(StagePlasticity(sim));
  {
    // Rates of the step just taken for the next step's size: |a| / h and (div v)^2, both 1/time^2.
    Field<Vec2>      v, vp;
    Field<PetscReal> h;
    s.rate.resize(n);
    PetscCall(v.Get(sim->swarm, field::v));
    PetscCall(vp.Get(sim->swarm, field::v_prev));
    PetscCall(h.Get(sim->swarm, field::h));
    for (PetscInt i = 0; i < n; i++) s.rate[i] = std::max(std::sqrt(Norm2(v[i] - vp[i])) / (dt * h[i]), s.divv[i] * s.divv[i]);
    PetscCall(h.Restore());
    PetscCall(vp.Restore());
    PetscCall(v.Restore());
  }
  sim->counters.pair_evaluations += (PetscLogDouble)(sim->geom_n.active + (sim->scheme.predicted_geometry ? sim->geom_star.active : 0));
  PetscCall(StageCheckFinite(sim, t + dt, ok));
  if (!*ok) PetscFunctionReturn(0);
  PetscCall(SwarmMigrate(sim, &reordered));
  if (reordered) {
    s.rate.clear(); // indexed by the old order
    PetscCall(SimBuildNeighbours(sim));
  }
  sim->counters.steps++;
  PetscFunctionReturn(0);
}

PetscErrorCode StageCheckFinite(Sim sim, PetscReal t, PetscBool *ok)
{
  PetscInt          n, bad = -1, badg;
  const char       *what = "";
  Field<Vec2>       x, v;
  Field<PetscReal>  rho, e, p;
  Field<Stress>     S;
  Field<PetscInt64> pid;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_FiniteCheck, 0, 0, 0, 0));
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(e.Get(sim->swarm, field::e));
  PetscCall(p.Get(sim->swarm, field::p));
  PetscCall(S.Get(sim->swarm, field::S));
  PetscCall(pid.Get(sim->swarm, field::pid));
  for (PetscInt i = 0; i < n && bad < 0; i++) {
    if (!std::isfinite(x[i].x) || !std::isfinite(x[i].y)) what = "position";
    else if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) what = "velocity";
    else if (!std::isfinite(rho[i]) || !(rho[i] > 0.0)) what = "density";
    else if (!std::isfinite(e[i])) what = "internal energy";
    else if (!std::isfinite(p[i])) what = "pressure";
    else if (!std::isfinite(S[i].xx) || !std::isfinite(S[i].xy) || !std::isfinite(S[i].yy) || !std::isfinite(S[i].zz)) what = "deviatoric stress";
    else continue;
    bad = i;
    PetscCall(PetscSNPrintf(sim->diverged_msg, sizeof(sim->diverged_msg), "non-finite or non-positive %s at particle id %" PetscInt64_FMT " (x, y) = (%g, %g) m, t = %g s (rho %g, p %g, v (%g, %g))", what, (PetscInt64)pid[i], (double)x[i].x,
                            (double)x[i].y, (double)t, (double)rho[i], (double)p[i], (double)v[i].x, (double)v[i].y));
  }
  PetscCall(pid.Restore());
  PetscCall(S.Restore());
  PetscCall(p.Restore());
  PetscCall(e.Restore());
  PetscCall(rho.Restore());
  PetscCall(v.Restore());
  PetscCall(x.Restore());
  PetscCall(MPIU_Allreduce(&bad, &badg, 1, MPIU_INT, MPI_MAX, sim->comm));
  *ok = badg < 0 ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscLogEventEnd(MCSPH_FiniteCheck, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode SimComputeStableStep(Sim sim, PetscReal *dt)
{
  PetscInt         n;
  PetscReal        dtmin = PETSC_MAX_REAL;
  Field<Vec2>      v;
  Field<PetscReal> rho, e, h;
  Field<PetscInt>  body;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_StableStep, 0, 0, 0, 0));
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(e.Get(sim->swarm, field::e));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(body.Get(sim->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Material &mat = sim->bodies[body[i]].material;
    // Longitudinal wave speed: EOS sound speed (floored at 10% of the reference bulk modulus, so a state in deep
    // tension cannot make the step unbounded) plus the shear stiffness 4 mu / (3 rho).
    const PetscReal c2  = std::max(eos::SoundSpeed2(mat.mg, mat.a, rho[i], e[i]), 0.01 * mat.mg.c0 * mat.mg.c0);
    const PetscReal c   = std::sqrt(c2 + (sim->scheme.strength ? 4.0 * mat.mu / (3.0 * rho[i]) : 0.0));
    dtmin               = std::min(dtmin, h[i] / (c + std::sqrt(Norm2(v[i]))));
    // Acceleration and compression limits (Monaghan's sqrt(h/|a|); |div v| dt bounds the density change per step)
    // from the last step's rates: the sound-speed limit alone misses a particle whose state stiffens within a step.
    if ((PetscInt)sim->scratch.rate.size() == n && sim->scratch.rate[i] > 0.0) dtmin = std::min(dtmin, 1.0 / std::sqrt(sim->scratch.rate[i]));
  }
  PetscCall(body.Restore());
  PetscCall(h.Restore());
  PetscCall(e.Restore());
  PetscCall(rho.Restore());
  PetscCall(v.Restore());
  PetscCall(MPIU_Allreduce(&dtmin, dt, 1, MPIU_REAL, MPI_MIN, sim->comm));
  *dt *= sim->scheme.cfl;
  PetscCall(PetscLogEventEnd(MCSPH_StableStep, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode SimComputeTotals(Sim sim, Totals *tot)
{
  PetscInt         n;
  PetscReal        loc[9] = {sim->counters.escaped_mass, sim->counters.escaped_px, sim->counters.escaped_py, 0, 0, 0, 0, 0, sim->counters.escaped_energy}, glob[9];
  Field<Vec2>      v;
  Field<PetscReal> m, e;

  PetscFunctionBeginUser;
  PetscCall(SwarmGetLocalSize(sim, &n));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(e.Get(sim->swarm, field::e));
  for (PetscInt i = 0; i < n; i++) {
    loc[3] += m[i];
    loc[4] += m[i] * v[i].x;
    loc[5] += m[i] * v[i].y;
    loc[6] += 0.5 * m[i] * Norm2(v[i]);
    loc[7] += m[i] * e[i];
  }
  PetscCall(e.Restore());
  PetscCall(m.Restore());
  PetscCall(v.Restore());
  PetscCall(MPIU_Allreduce(loc, glob, 9, MPIU_REAL, MPI_SUM, sim->comm));
  // Particles removed outside the domain (each rank books its own) keep their share in the totals.
  tot->mass     = glob[3] + glob[0];
  tot->px       = glob[4] + glob[1];
  tot->py       = glob[5] + glob[2];
  tot->kinetic  = glob[6];
  tot->internal = glob[7];
  tot->total    = glob[6] + glob[7] + glob[8];
  PetscCall(SwarmGetSize(sim, &tot->n));
  PetscFunctionReturn(0);
}
} // namespace mcsph
