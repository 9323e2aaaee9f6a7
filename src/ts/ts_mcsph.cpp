// The TS type "mcsph". Its step computes the step size (CFL-limited from the EOS sound speed and shear modulus, or
// the fixed -ts_dt), clips it to the final time (TS_EXACTFINALTIME_MATCHSTEP), and runs SimStep. A non-finite
// value ends the solve with TS_DIVERGED_STEP_REJECTED and the run's message naming field, particle, place and time.
// The private TS header is used here only, to set ptime and time_step as every TS implementation does.
#include <petsc/private/tsimpl.h>
#include "mcsph/ts_mcsph.hpp"
#include "mcsph/monitor.hpp"

namespace mcsph {
// Every sim->check.interval steps: a run that has lost (or gained) more than the bound on its energy is no longer a
// simulation (the step can shrink towards zero there instead of producing a non-finite value). The message names the
// state; the run then ends at its next step. The energy is a plain sum (SimComputeEnergy): against a bound of order
// 0.1-1 its rounding, some 1e-16, cannot decide, and it costs a tenth of the exact sum of the conservation totals.
static PetscErrorCode EnergyCheck(Sim sim, PetscInt step, PetscReal t)
{
  PetscReal E;

  PetscFunctionBeginUser;
  if (!(sim->check.max_energy_error > 0.0) || step % sim->check.interval) PetscFunctionReturn(0);
  PetscCall(SimComputeEnergy(sim, &E));
  const PetscReal err = sim->E0 != 0.0 ? (E - sim->E0) / sim->E0 : NAN;
  if (std::isfinite(err) && std::abs(err) > sim->check.max_energy_error) {
    StabilitySample st;
    PetscInt        full = 0;
    PetscCall(StabilityEvaluate(sim, 0.25, &full, &st)); // for the message only: its pair distance and density ratio
    PetscCall(PetscSNPrintf(sim->diverged_msg, sizeof(sim->diverged_msg),
                            "energy error %g exceeds -mcsph_stability_max_energy_error %g at step %" PetscInt_FMT
                            ", t = %g s (smallest pair distance %g dx, max rho/rho0 %g)",
                            (double)err, (double)sim->check.max_energy_error, step, (double)t,
                            (double)st.min_pair_distance_rel, (double)st.max_density_ratio));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode TSStep_MCSPH(TS ts)
{
  Sim       sim;
  PetscReal dt = ts->time_step;
  PetscBool ok;

  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &sim));
  // The last step's energy check found the run diverged: end the solve before this step, as for a non-finite value
  // (the state stays that of the last completed step).
  if (sim->diverged_msg[0]) {
    ts->reason = TS_DIVERGED_STEP_REJECTED;
    PetscFunctionReturn(0);
  }
  if (sim->adaptive) PetscCall(SimComputeStableStep(sim, &dt));
  if (ts->exact_final_time == TS_EXACTFINALTIME_MATCHSTEP && ts->ptime + dt > ts->max_time)
    dt = ts->max_time - ts->ptime;
  PetscCheck(dt > 0.0 && std::isfinite(dt), sim->comm, PETSC_ERR_PLIB, "Non-positive step %g at t = %g", (double)dt,
             (double)ts->ptime);
  ts->time_step = dt;
  PetscCall((*sim->ops.step)(sim, ts->ptime, dt, &ok));
  if (!ok) {
    ts->reason = TS_DIVERGED_STEP_REJECTED;
    PetscFunctionReturn(0);
  }
  ts->ptime += dt;
  PetscCall(EnergyCheck(sim, ts->steps + 1, ts->ptime));
  PetscFunctionReturn(0);
}

static PetscErrorCode TSSetUp_MCSPH(TS)
{
  return 0;
}
static PetscErrorCode TSReset_MCSPH(TS)
{
  return 0;
}
static PetscErrorCode TSDestroy_MCSPH(TS)
{
  return 0;
}

static PetscErrorCode TSView_MCSPH(TS ts, PetscViewer viewer)
{
  Sim       sim;
  PetscBool ascii;
  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &sim));
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (ascii && sim) {
    if (sim->ops.view) PetscCall((*sim->ops.view)(sim, viewer));
    if (sim->adaptive)
      PetscCall(PetscViewerASCIIPrintf(viewer, "  step: CFL %g of min h/(c + |v|)\n", (double)sim->scheme.cfl));
    else PetscCall(PetscViewerASCIIPrintf(viewer, "  step: fixed %g s\n", (double)sim->dt_fixed));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode TSCreate_MCSPH(TS ts)
{
  PetscFunctionBeginUser;
  ts->ops->step    = TSStep_MCSPH;
  ts->ops->setup   = TSSetUp_MCSPH;
  ts->ops->reset   = TSReset_MCSPH;
  ts->ops->destroy = TSDestroy_MCSPH;
  ts->ops->view    = TSView_MCSPH;
  ts->usessnes     = PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode TSCreateMCSPH(Sim sim, TS *ts)
{
  static PetscBool registered = PETSC_FALSE;
  Vec              clock;
  PetscBool        dtset, ismcsph;
  TSType           type;

  PetscFunctionBeginUser;
  if (!registered) PetscCall(TSRegister("mcsph", TSCreate_MCSPH));
  registered = PETSC_TRUE;
  PetscCall(TSCreate(sim->comm, ts));
  PetscCall(TSSetApplicationContext(*ts, sim));
  PetscCall(TSSetType(*ts, "mcsph"));
  PetscCall(TSSetTime(*ts, -sim->t_contact));
  PetscCall(TSSetMaxTime(*ts, sim->t_end));
  PetscCall(TSSetMaxSteps(*ts, PETSC_MAX_INT));
  PetscCall(TSSetExactFinalTime(*ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetErrorIfStepFails(*ts, PETSC_FALSE));
  // The particle state lives in the swarm; TS holds only this empty vector as its "solution".
  PetscCall(VecCreateMPI(sim->comm, 0, PETSC_DETERMINE, &clock));
  PetscCall(TSSetSolution(*ts, clock));
  PetscCall(VecDestroy(&clock));
  PetscCall(PetscOptionsHasName(NULL, NULL, "-ts_dt", &dtset));
  PetscCall(TSSetFromOptions(*ts));
  PetscCall(TSGetType(*ts, &type));
  PetscCall(PetscStrcmp(type, "mcsph", &ismcsph));
  PetscCheck(ismcsph, sim->comm, PETSC_ERR_ARG_WRONG,
             "mcsph integrates with its own TS type: -ts_type must be mcsph, got %s", type);
  PetscCall(TSGetMaxTime(*ts, &sim->t_stop));
  if (dtset) {
    PetscCall(TSGetTimeStep(*ts, &sim->dt_fixed));
    PetscCheck(sim->dt_fixed > 0.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-ts_dt must be positive");
    sim->adaptive = PETSC_FALSE;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode TSSetUpMCSPH(Sim sim, TS ts)
{
  PetscReal dt;

  PetscFunctionBeginUser;
  PetscCall(SimComputeStableStep(sim, &dt));
  if (sim->adaptive) PetscCall(TSSetTimeStep(ts, dt));
  else {
    PetscCall(PetscInfo(ts, "Fixed step %g s (CFL-limited step at start %g s)\n", (double)sim->dt_fixed, (double)dt));
    if (sim->dt_fixed > dt / sim->scheme.cfl)
      PetscCall(PetscPrintf(sim->comm,
                            "mcsph: warning: -ts_dt %g exceeds the CFL-1 step %g s at start; expect instability\n",
                            (double)sim->dt_fixed, (double)(dt / sim->scheme.cfl)));
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
