// One MCSPH step in the paper's order (section 5): neighbours and geometry, then the stages of the pipeline the scene
// called for (pipeline.cpp: body force Eq. 22, deviatoric stress Eq. 23.2, holds, r* Eq. 23.3, continuity Eq. 24, EOS,
// pressure correction Eqs. 25.1-25.2, trapezoidal positions Eq. 25.3, energy Eqs. 19 and 26, Jaumann Eqs. 27-29, von
// Mises Eqs. 33-35) with the halo refreshes they need, the finiteness check; migration with the pair-list rebuild.
#include <cmath>
#include "mcsph/stages.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/halo.hpp"
#include "mcsph/log.hpp"
#include "mcsph/pipeline.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/stages/conventional_terms.hpp"

namespace mcsph {
// The halo refresh a pipeline stage needs before it runs: the fields it reads at a neighbour that an earlier stage of
// the step changed (the start-of-step state r, v(t - dt), rho, S is refreshed by SimStep). Each refresh happens once
// per step, before the first stage that needs it; no stage writes these fields after a stage that reads them.
PetscErrorCode StageHaloRefresh(Sim sim, StageFn stage)
{
  Ghosted &g = sim->particles->ghost;

  PetscFunctionBeginUser;
  const bool wants_vstar = stage == StagePredictedGeometry || stage == StageContinuity;
  const bool wants_rhop  = stage == StagePressureCorrection || stage == StageRemedyArtificialViscosity || stage == StageJaumann;
  const bool wants_v     = stage == StagePositionUpdate || stage == StageEnergy || stage == StageJaumann || stage == StageDensity;
  if (wants_vstar && !sim->particles->halo.fresh_vstar)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::v_star, g.v_star}
    })); // v** after the deviatoric step and holds
  if (wants_rhop && !sim->particles->halo.fresh_rhop)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::rho, g.rho},
                                 {field::p,   g.p  }
    })); // rho* (Eq. 24), P (EOS)
  if (wants_v && !sim->particles->halo.fresh_v)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::v, g.v}
    })); // v(t) of Eq. 25.2, after holds
  // The remedies (off by default) read a field at a neighbour and then change it: their refresh is their own and
  // leaves the field to be refreshed again for the stages after them.
  if (stage == StageRemedyArtificialStress)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::v_star, g.v_star},
                                 {field::p,      g.p     }
    })); // v* after the body force, P at t - dt
  if (stage == StageRemedyArtificialViscosity)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::v, g.v},
                                 {field::e, g.e}
    })); // v(t) of Eq. 25.2, e (sound speed)
  sim->particles->halo.fresh_vstar = (PetscBool)(sim->particles->halo.fresh_vstar || wants_vstar);
  sim->particles->halo.fresh_rhop  = (PetscBool)(sim->particles->halo.fresh_rhop || wants_rhop);
  sim->particles->halo.fresh_v     = (PetscBool)(sim->particles->halo.fresh_v || wants_v);
  PetscFunctionReturn(0);
}

// Longitudinal wave speed of the step limit: the EOS sound speed (floored at 10% of the reference sound speed, so a
// state in deep tension cannot make the step unbounded) plus the shear stiffness 4 mu / (3 rho) of a body with strength.
static PetscReal WaveSpeed(Sim sim, const Material &mat, PetscReal rho, PetscReal e)
{
  const PetscReal c2 = std::max(eos::SoundSpeed2(mat.eos, rho, e), 0.01 * eos::ReferenceSoundSpeed2(mat.eos));
  return std::sqrt(c2 + (sim->pipeline.has_S && mat.HasStrength() ? 4.0 * mat.mu / (3.0 * rho) : 0.0));
}

PetscErrorCode SimStep(Sim sim, PetscReal t, PetscReal dt, PetscBool *ok)
{
  PetscInt n, nx;
  Scratch &s = sim->scratch;
  Ghosted &g = sim->particles->ghost;

  PetscFunctionBeginUser;
  // A monitor that found the run diverged (the stability bound on the energy error) leaves its message here: end the
  // solve as for a non-finite value, before the step (TSSolve resets a reason set from a monitor).
  if (sim->diverged_msg[0]) {
    *ok = PETSC_FALSE;
    PetscFunctionReturn(0);
  }
  PetscCall(ParticlesUpdateNeighbours(sim->particles));
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  nx = n + sim->particles->halo.ng;
  s.acc.resize(nx);
  s.divv.resize(nx);
  s.dedt.resize(nx);
  s.L.resize(nx);
  s.xstart.resize(n);
  s.rho_n.resize(n);
  s.vol.resize(nx);
  s.pr.resize(nx);
  s.Sr_n.resize(nx);
  // Halo refresh for the geometry and the deviatoric step: r, v (as v(t - dt)), rho and S at t - dt.
  if (sim->pipeline.has_S)
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::x,   g.x     },
                                 {field::v,   g.v_prev},
                                 {field::rho, g.rho   },
                                 {field::S,   g.S     }
    }));
  else
    PetscCall(HaloUpdateFields(sim->particles,
                               {
                                 {field::x,   g.x     },
                                 {field::v,   g.v_prev},
                                 {field::rho, g.rho   }
    }));
  sim->particles->halo.fresh_vstar = sim->particles->halo.fresh_rhop = sim->particles->halo.fresh_v = PETSC_FALSE;
  s.remedy_b.clear(); // the remedies of this step fill it (RemedyBracketAdd)
  if (sim->scheme.type == SchemeType::MCSPH) {
    s.R.resize(nx);  // StageRemedyArtificialStress
    s.cs.resize(nx); // StageRemedyArtificialViscosity
  }
  {
    Field<Vec2>      x, v, vp, vs;
    Field<PetscReal> rho;
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(vp.Get(sim->particles->swarm, field::v_prev));
    PetscCall(vs.Get(sim->particles->swarm, field::v_star));
    PetscCall(rho.Get(sim->particles->swarm, field::rho));
    PetscCall(PetscLogEventBegin(MCSPH_Geometry, 0, 0, 0, 0));
    PetscCall(PairGeometryCompute(sim->particles->domain, sim->particles->pairs, g.x.data(), g.h.data(), sim->particles->geom_n));
    PetscCall(PetscLogEventEnd(MCSPH_Geometry, 0, 0, 0, 0));
    if (sim->scheme.gradient_correction == GradientCorrection::Linear) PetscCall(PairGeometryCorrect(sim, g.x.data(), sim->particles->geom_n));
    for (PetscInt i = 0; i < n; i++) {
      s.xstart[i] = x[i];
      vp[i]       = v[i];
      vs[i]       = v[i]; // v* of Eq. 22 without a body force
      s.rho_n[i]  = rho[i];
    }
  }
  PetscCall(PipelineApply(sim, dt));
  {
    // Rates of the step just taken for the next step's size: |a| / h and (div v)^2, both 1/time^2.
    Field<Vec2>      v, vp;
    Field<PetscReal> h;
    s.rate.resize(n);
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(vp.Get(sim->particles->swarm, field::v_prev));
    PetscCall(h.Get(sim->particles->swarm, field::h));
    for (PetscInt i = 0; i < n; i++) s.rate[i] = std::max(std::sqrt(Norm2(v[i] - vp[i])) / (dt * h[i]), s.divv[i] * s.divv[i]);
    if ((PetscInt)s.av_signal.size() == n) { // the MCSPH artificial viscosity ran: h / (c + its signal speed + |v|)
      Field<PetscReal> rho, e;
      Field<PetscInt>  body;
      PetscCall(rho.Get(sim->particles->swarm, field::rho));
      PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
      PetscCall(body.Get(sim->particles->swarm, field::body));
      for (PetscInt i = 0; i < n; i++) {
        const PetscReal w = (WaveSpeed(sim, sim->bodies[body[i]].material, rho[i], e.Value(i)) + s.av_signal[i] + std::sqrt(Norm2(v[i]))) / h[i];
        s.rate[i]         = std::max(s.rate[i], w * w);
      }
      s.av_signal.clear();
    }
  }
  {
    // Pair evaluations as one rank counts them: a pair with a ghost end is held by both ranks, half each.
    PetscInt cross = 0;
    for (size_t k = 0; k < sim->particles->geom_n.j.size(); k++) cross += sim->particles->geom_n.j[k] >= n || sim->particles->geom_n.i[k] >= n;
    const PetscLogDouble per_pass = (PetscLogDouble)sim->particles->geom_n.active - 0.5 * (PetscLogDouble)cross;
    sim->counters.pair_evaluations += per_pass * (sim->scheme.predicted_geometry ? 2.0 : 1.0);
  }
  PetscCall(StageCheckFinite(sim, t + dt, ok));
  if (!*ok) PetscFunctionReturn(0);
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
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(x.Get(sim->particles->swarm, field::x));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
  PetscCall(p.Get(sim->particles->swarm, field::p));
  PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
  PetscCall(pid.Get(sim->particles->swarm, field::pid));
  for (PetscInt i = 0; i < n && bad < 0; i++) {
    if (!std::isfinite(x[i].x) || !std::isfinite(x[i].y)) what = "position";
    else if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) what = "velocity";
    else if (!std::isfinite(rho[i]) || !(rho[i] > 0.0)) what = "density";
    else if (!std::isfinite(e.Value(i))) what = "internal energy";
    else if (!std::isfinite(p[i])) what = "pressure";
    else if (S.Present() && (!std::isfinite(S[i].xx) || !std::isfinite(S[i].xy) || !std::isfinite(S[i].yy) || !std::isfinite(S[i].zz))) what = "deviatoric stress";
    else continue;
    bad = i;
    PetscCall(PetscSNPrintf(sim->diverged_msg, sizeof(sim->diverged_msg), "non-finite or non-positive %s at particle id %" PetscInt64_FMT " (x, y) = (%g, %g) m, t = %g s (rho %g, p %g, v (%g, %g))", what, (PetscInt64)pid[i], (double)x[i].x,
                            (double)x[i].y, (double)t, (double)rho[i], (double)p[i], (double)v[i].x, (double)v[i].y));
  }
  // The same reduction tells every rank whether the pair list is stale for the next step (UpdateNeighbours).
  PetscInt red[2] = {bad, PairListStale(sim->particles->domain, sim->particles->pairs, n, x.data) ? 1 : 0}, gred[2];
  PetscCall(MPIU_Allreduce(red, gred, 2, MPIU_INT, MPI_MAX, sim->comm));
  badg            = gred[0];
  sim->particles->halo.stale = gred[1] ? PETSC_TRUE : PETSC_FALSE;
  *ok             = badg < 0 ? PETSC_TRUE : PETSC_FALSE;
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
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
  PetscCall(h.Get(sim->particles->swarm, field::h));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  for (PetscInt i = 0; i < n; i++) {
    const Material &mat = sim->bodies[body[i]].material;
    const PetscReal c   = WaveSpeed(sim, mat, rho[i], e.Value(i));
    // The conventional scheme's artificial viscosity adds its signal speed (Monaghan 1992), from the last step's phi
    // (the MCSPH remedy's enters through the rates below).
    const bool      av  = sim->scheme.type == SchemeType::Conventional;
    const PetscReal phm = (PetscInt)sim->scratch.av_phimax.size() == n ? sim->scratch.av_phimax[i] : 0.0;
    const PetscReal cav = av ? pair::ViscositySignalSpeed(c, phm, sim->scheme.av_alpha, sim->scheme.av_beta) : 0.0;
    dtmin               = std::min(dtmin, h[i] / (c + cav + std::sqrt(Norm2(v[i]))));
    // Acceleration and compression limits (Monaghan's sqrt(h/|a|); |div v| dt bounds the density change per step)
    // from the last step's rates: the sound-speed limit alone misses a particle whose state stiffens within a step.
    if ((PetscInt)sim->scratch.rate.size() == n && sim->scratch.rate[i] > 0.0) dtmin = std::min(dtmin, 1.0 / std::sqrt(sim->scratch.rate[i]));
  }
  PetscCall(MPIU_Allreduce(&dtmin, dt, 1, MPIU_REAL, MPI_MIN, sim->comm));
  *dt *= sim->scheme.cfl;
  PetscCall(PetscLogEventEnd(MCSPH_StableStep, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode SimComputeTotals(Sim sim, Totals *tot)
{
  PetscInt         n;
  PetscReal        glob[9];
  Field<Vec2>      v;
  Field<PetscReal> m, e, rho;
  Field<Stress>    S;
  Field<PetscInt>  body;
  ExactSum         sum(9); // the same totals on any number of ranks (reduce.hpp)

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  PetscCall(v.Get(sim->particles->swarm, field::v));
  PetscCall(m.Get(sim->particles->swarm, field::m));
  PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
  PetscCall(rho.Get(sim->particles->swarm, field::rho));
  PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
  PetscCall(body.Get(sim->particles->swarm, field::body));
  if (sim->counters.escaped_mass != 0.0) {
    sum.Add(0, sim->counters.escaped_mass);
    sum.Add(1, sim->counters.escaped_px);
    sum.Add(2, sim->counters.escaped_py);
    sum.Add(8, sim->counters.escaped_energy);
  }
  for (PetscInt i = 0; i < n; i++) {
    sum.Add(3, m[i]);
    sum.Add(4, m[i] * v[i].x);
    sum.Add(5, m[i] * v[i].y);
    sum.Add(6, 0.5 * m[i] * Norm2(v[i]));
    // Without the energy equation the internal energy is the elastic energy stored in the particle (material.hpp).
    sum.Add(7, m[i] * (e.Present() ? e[i] : StoredElasticEnergy(sim->bodies[body[i]].material, rho[i], S.Value(i))));
  }
  PetscCall(sum.Reduce(sim->comm, glob));
  // Particles removed outside the domain (each rank books its own) keep their share in the totals.
  tot->mass     = glob[3] + glob[0];
  tot->px       = glob[4] + glob[1];
  tot->py       = glob[5] + glob[2];
  tot->kinetic  = glob[6];
  tot->internal = glob[7];
  tot->total    = glob[6] + glob[7] + glob[8];
  PetscCall(ParticlesGetSize(sim->particles, &tot->n));
  PetscFunctionReturn(0);
}
} // namespace mcsph
