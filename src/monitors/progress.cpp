// The progress monitor (-mcsph_monitor_progress SECONDS, default 5, 0 off): a TS monitor that prints, every so many
// seconds of wall time, the step, the time against the end time, dt, the particles, the wall time so far and an
// estimate of the time left (from the simulated time per wall second so far). Rank 0 decides and prints alone, so
// the monitor takes no collective call and costs one clock read per step.
#include <petscts.h>
#include "mcsph/monitor.hpp"

namespace mcsph {
namespace {
struct Progress {
  Sim            sim;
  PetscReal      interval;            // seconds of wall time between lines
  PetscLogDouble start = 0, last = 0; // wall clock at the first observed step and at the last line
  PetscReal      t_start = 0;         // simulated time at the first observed step
  bool           started = false;
};

PetscErrorCode ProgressMonitor(TS ts, PetscInt step, PetscReal t, Vec, void *ctx)
{
  Progress      *pg = (Progress *)ctx;
  PetscLogDouble now;
  PetscReal      t_end, dt;

  PetscFunctionBeginUser;
  PetscCall(PetscTime(&now));
  if (!pg->started) {
    pg->started = true;
    pg->start = pg->last = now;
    pg->t_start          = t;
    PetscFunctionReturn(0);
  }
  if (now - pg->last < pg->interval) PetscFunctionReturn(0);
  pg->last = now;
  PetscCall(TSGetMaxTime(ts, &t_end));
  PetscCall(TSGetTimeStep(ts, &dt));
  const PetscReal elapsed = (PetscReal)(now - pg->start), rate = (t - pg->t_start) / elapsed; // sim s per wall s
  const Sim       sim = pg->sim;
  const PetscInt  n   = sim->N0 - sim->particles->escaped;
  if (rate > 0.0)
    PetscCall(PetscPrintf(PETSC_COMM_SELF,
                          "mcsph: step %" PetscInt_FMT ", t %.4g of %.4g us, dt %.3g s, %" PetscInt_FMT
                          " particles, %.0f s elapsed, about %.0f s left\n",
                          step, (double)(t * 1e6), (double)(t_end * 1e6), (double)dt, n, (double)elapsed,
                          (double)((t_end - t) / rate)));
  PetscFunctionReturn(0);
}

PetscErrorCode ProgressDestroy(void **ctx)
{
  delete (Progress *)*ctx;
  *ctx = nullptr;
  return 0;
}
} // namespace

PetscErrorCode ProgressMonitorSetFromOptions(Sim sim, TS ts)
{
  PetscReal   interval = 5.0;
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscOptionsBegin(sim->comm, NULL, "Progress of a run", "mcsph");
  PetscCall(PetscOptionsReal("-mcsph_monitor_progress",
                             "Seconds of wall time between progress lines on rank 0 (step, t, dt, particles, elapsed, "
                             "time left); 0 off",
                             "ProgressMonitorSetFromOptions", interval, &interval, NULL));
  PetscOptionsEnd();
  PetscCheck(interval >= 0.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-mcsph_monitor_progress must be non-negative (0: off), got %g", (double)interval);
  PetscCallMPI(MPI_Comm_rank(sim->comm, &rank));
  if (interval > 0.0 && rank == 0)
    PetscCall(TSMonitorSet(ts, ProgressMonitor, new Progress{sim, interval}, ProgressDestroy));
  PetscFunctionReturn(0);
}
} // namespace mcsph
