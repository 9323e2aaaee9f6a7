// The conventional SPH baseline as a scheme (scheme.hpp): its stage list (one right-hand side and its update) and
// its step, the explicit midpoint predictor-corrector that runs the list twice (stages.cpp has the stages).
#include <algorithm>
#include <cmath>
#include "mcsph/log.hpp"
#include "mcsph/scheme.hpp"
#include "mcsph/stages.hpp"

namespace mcsph {
// One right-hand side on the current state and its update: every term of Eqs. 14-16 and the optional effects.
namespace {
bool ViscosityOn(const _p_Sim *sim)
{
  return sim->scheme.av_alpha > 0.0 || sim->scheme.av_beta > 0.0;
}
bool ArtStressOn(const _p_Sim *sim)
{
  return sim->scheme.art_stress_eps > 0.0;
}
bool XSPHOn(const _p_Sim *sim)
{
  return sim->scheme.xsph_eps > 0.0;
}

using namespace field;
const int kCore = -1;

// Each record: name, equations; log event, effect; swarm fields read and written, ghosts read (none: the scheme runs
// on one rank); step products consumed and produced, own scratch; apply function and its condition; what it also
// uses when an effect is on (pipeline.hpp).
// clang-format off
const Stage ConvStages[] = {
  {"Geometry", "kernel gradients on the pass's positions (r(t), then r(t + dt/2))",
   &MCSPH_Geometry, kCore,
   /* reads */ {x, h}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvGeometry},
  {"EOS", "p = p(rho, e) (Eqs. 30-32 or the material's EOS)",
   &MCSPH_EOS, kCore,
   /* reads */ {rho, body}, /* writes */ {p}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ nullptr,
   StageEOS, nullptr,
   /* with energy */ {{Effect::Energy, {e}, {}, {}}}},
  {"ConvContinuity", "Eq. 14: drho/dt = -rho tr L, L by Eqs. 7-8",
   &MCSPH_ConvContinuity, kCore,
   /* reads */ {m, rho, v}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvContinuity},
  {"ConvMomentum", "Eqs. 15-16: dv/dt and de/dt with sigma = S - p I (Eq. 26)",
   &MCSPH_ConvMomentum, kCore,
   /* reads */ {m, p, rho, v}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvMomentum, nullptr,
   /* with strength */ {{Effect::Strength, {S}, {}, {}}}},
  {"ArtViscosity", "Eqs. 20-21: Monaghan's Pi_ij in Eqs. 15-16",
   &MCSPH_ArtificialViscosity, kCore,
   /* reads */ {x, v, m, h, rho, body}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageArtificialViscosity, ViscosityOn,
   /* with energy */ {{Effect::Energy, {e}, {}, {}}}},
  {"ArtStress", "Monaghan 2000, Gray et al. 2001: artificial stress in Eqs. 15-16",
   &MCSPH_ArtificialStress, kCore,
   /* reads */ {x, v, m, h, rho, p}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageArtificialStress, ArtStressOn,
   /* with strength */ {{Effect::Strength, {S}, {}, {}}}},
  {"XSPH", "Monaghan 1989: the velocity that moves the particles",
   &MCSPH_XSPH, kCore,
   /* reads */ {x, v, m, h, rho}, /* writes */ {}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageXSPH, XSPHOn},
  {"ConvUpdate", "q = q(t) + tau f (midpoint predictor-corrector), Jaumann rate Eqs. 27-29, body force",
   &MCSPH_ConvUpdate, kCore,
   /* reads */ {x, v, rho, body}, /* writes */ {x, v, rho}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvUpdate, nullptr,
   /* with strength, energy */ {{Effect::Strength, {S}, {S}, {}}, {Effect::Energy, {e}, {e}, {}}}},
  {"Plasticity", "Eqs. 33-35: von Mises limit S -> f S",
   &MCSPH_Plasticity, (int)Effect::Plasticity,
   /* reads */ {S, body}, /* writes */ {S}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ nullptr,
   StagePlasticity},
};
// clang-format on

PetscErrorCode ConventionalStageList(Sim sim, std::vector<Stage> &stages)
{
  PetscFunctionBeginUser;
  PetscCheck(!sim->pipeline.on[(int)Effect::Hold], sim->comm, PETSC_ERR_SUP,
             "-mcsph_scheme conventional does not support held bodies (the Hold effect) yet; release them with "
             "-mcsph_<body>_hold 0 or use -mcsph_scheme mcsph");
  stages.clear();
  for (const Stage &s : ConvStages) {
    if (s.effect >= 0 && !sim->pipeline.on[s.effect]) continue;
    if (s.when && !s.when(sim)) continue;
    stages.push_back(s);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ConventionalStep(Sim sim, PetscReal t, PetscReal dt, PetscBool *ok)
{
  PetscInt    n;
  auto       &s  = sim->scratch.conv;
  auto       &st = sim->scratch.step;
  PetscMPIInt size;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  PetscCheck(size == 1, sim->comm, PETSC_ERR_SUP,
             "-mcsph_scheme conventional runs on one rank: its stages do not read the particle halo yet (got %d ranks)",
             (int)size);
  PetscCall(
    ParticlesUpdateNeighbours(sim->particles)); // migration and rebuild when the list is stale: indices may change here
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  s.acc.resize(n);
  s.dedt.resize(n);
  s.drho.resize(n);
  s.L.resize(n);
  s.vol.resize(n);
  s.pr.resize(n);
  s.Sr_n.resize(n);
  s.cs.resize(n);
  st.av_phimax.resize(n);
  s.R.resize(n);
  s.tension.resize(n);
  s.vpos.resize(n);
  s.xstart.resize(n);
  s.v_n.resize(n);
  s.rho_n.resize(n);
  s.e_n.resize(n);
  s.S_n.resize(n);
  {
    Field<Vec2>      x, v, vp;
    Field<PetscReal> h, rho, e;
    Field<Stress>    S;
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(vp.Get(sim->particles->swarm, field::v_prev));
    PetscCall(h.Get(sim->particles->swarm, field::h));
    PetscCall(rho.Get(sim->particles->swarm, field::rho));
    PetscCall(e.GetOptional(sim->particles->swarm, field::e, sim->pipeline.has_e));
    PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
    for (PetscInt i = 0; i < n; i++) {
      s.xstart[i] = x[i];
      s.v_n[i] = vp[i] = v[i];
      s.rho_n[i]       = rho[i];
      s.e_n[i]         = e.Value(i);
      s.S_n[i]         = S.Value(i);
    }
  }
  // Predictor to t + dt/2 on the geometry of r(t), corrector to t + dt on the geometry of r(t + dt/2).
  s.pass = 0;
  PetscCall(PipelineApply(sim, 0.5 * dt));
  s.pass = 1;
  PetscCall(PipelineApply(sim, dt));
  PetscCall(PetscLogEventBegin(MCSPH_EOS, 0, 0, 0, 0));
  PetscCall(StageEOS(sim, dt)); // p of the new state, for the monitors and the next step's size
  PetscCall(PetscLogEventEnd(MCSPH_EOS, 0, 0, 0, 0));
  {
    // Rates of the step just taken for the next step's size, as in SimStep: |a| / h and (div v)^2.
    Field<PetscReal> h;
    st.rate.resize(n);
    PetscCall(h.Get(sim->particles->swarm, field::h));
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal divv = s.L[i].xx + s.L[i].yy;
      st.rate[i]           = std::max(std::sqrt(Norm2(s.acc[i])) / h[i], divv * divv);
    }
  }
  sim->counters.pair_evaluations += (PetscLogDouble)(sim->particles->geom_n.active + sim->particles->geom_star.active);
  PetscCall(StageCheckFinite(sim, t + dt, ok)); // also decides, for all ranks, whether the pair list is stale
  if (!*ok) PetscFunctionReturn(0);
  sim->counters.steps++;
  PetscFunctionReturn(0);
}

PetscErrorCode ConventionalView(Sim sim, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer,
                                   "  conventional SPH (paper Eqs. 14-16), midpoint predictor-corrector; artificial "
                                   "viscosity alpha %g beta %g, artificial stress eps %g, XSPH eps %g\n",
                                   (double)sim->scheme.av_alpha, (double)sim->scheme.av_beta,
                                   (double)sim->scheme.art_stress_eps, (double)sim->scheme.xsph_eps));
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode SchemeCreate_Conventional(SchemeOps *ops)
{
  PetscFunctionBeginUser;
  ops->create      = SchemeCreate_Conventional;
  ops->description = "Eqs. 14-16 with artificial viscosity, midpoint predictor-corrector";
  ops->default_cfl = 0.2; // the midpoint integrator is stable at a larger CFL than the split's energy budget allows
  ops->passes      = 2;
  ops->passes_view = "predictor dt/2, corrector dt";
  ops->viscous_step_limit = true; // its artificial viscosity is always on (Monaghan 1992: the signal speed)
  ops->default_av_alpha   = 1.0;  // Monaghan's viscosity is part of the scheme (Eqs. 20-21)
  ops->default_av_beta    = 1.0;
  ops->own_options        = {
           {"-mcsph_xsph", "XSPH, the velocity that moves the particles"}
  };
  // The step limit uses the last step's artificial-viscosity phi, which the checkpoint does not hold.
  ops->no_restart = "its step-limit state (the last step's artificial-viscosity phi) is not checkpointed";
  ops->stages     = ConventionalStageList;
  ops->step       = ConventionalStep;
  ops->view       = ConventionalView;
  PetscFunctionReturn(0);
}
} // namespace mcsph
