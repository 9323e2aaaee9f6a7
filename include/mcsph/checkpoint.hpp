#pragma once
// Checkpoint and restart (docs/usage.md, "Checkpoint and restart"). A checkpoint is an HDF5 file with everything the
// next step reads: every swarm field (positions, v, v(t - dt) of Eq. 25.3, v**, r*, m, rho, e, p, S, h, body, pid), the
// pair list's build positions (the list, and so the order of every pair sum, is rebuilt from them), the last step's
// rates and, for the conventional scheme, its viscosity's largest |phi_ij| per particle (they limit the next step),
// the step count, time and dt, the conservation books and reference totals, the monitors' and metrics' run state, and
// a fingerprint of the setup. It is written to FILE.tmp and renamed over FILE once complete, so the previous
// checkpoint stays until the new one is whole.
#include <csignal>
#include <string>
#include <vector>
#include <petscts.h>
#include "mcsph/sim.hpp"

namespace mcsph {
struct Scene;
struct CheckpointData; // a checkpoint read for a restart (checkpoint.cpp)

struct Checkpoint {
  std::string              path;                     // -mcsph_checkpoint FILE
  std::string              restart;                  // -mcsph_restart FILE (empty: a fresh run)
  PetscInt                 interval = 0;             // -mcsph_checkpoint_interval: steps between checkpoints (0: none)
  PetscReal                wall     = 0.0;           // -mcsph_checkpoint_wall: seconds of wall time between checkpoints
  std::vector<std::string> argv;                     // the command line, for the resume message
  std::vector<std::string> setup_keys, setup_values; // what a restart must match (case, scheme, bodies, layout)
  PetscLogDouble           t_solve = 0.0, t_last = 0.0; // wall clock at the solve's start and the last checkpoint
  PetscLogDouble           wall_before = 0.0;           // wall seconds of the runs this one continues
  PetscInt                 last_step   = -1;            // step of the last checkpoint written
  PetscInt                 written     = 0;
  int                      interrupted = 0; // the signal that stopped the run (0: none)
  CheckpointData          *data        = nullptr;
  struct sigaction         old_int, old_term;
  PetscBool                handlers = PETSC_FALSE;
};

// Reads the checkpoint options (sim->checkpoint); a restart file that is missing is an error here, before set-up.
PetscErrorCode            CheckpointCreate(Sim sim, int argc, char **argv);
// Whether this run continues a checkpoint (-mcsph_restart).
[[nodiscard]] inline bool CheckpointIsRestart(Sim sim)
{
  return sim->checkpoint && !sim->checkpoint->restart.empty();
}
// Called once the scene and the domain are known (SimSetUpDomain), before the particle layer: records the setup
// fingerprint; on a restart, reads and validates the file (complete, same case, particle count, scheme, bodies and
// layout) and takes its domain.
PetscErrorCode CheckpointSetUpScene(Sim sim, const Scene &scene);
// On a restart, fills the (empty) swarm with the checkpoint's particles, books and reference totals, and rebuilds
// the cell and pair lists from the stored build positions.
PetscErrorCode CheckpointLoadParticles(Sim sim);
// After the TS and the monitors exist: on a restart, sets the TS clock (time, step, dt) and the monitors' state;
// installs the end-of-step hook (periodic checkpoints, SIGINT/SIGTERM) and the signal handlers.
PetscErrorCode CheckpointSetUp(Sim sim, TS ts);
// The step and time a restarted run continues from (*step = -1: a fresh run); valid between SimSetUp and
// CheckpointSetUp, when the outputs open.
PetscErrorCode CheckpointRestartPoint(Sim sim, PetscInt *step, PetscReal *t);
// Writes a checkpoint of the state after the TS's current step (FILE.tmp, then renamed over FILE). Collective.
PetscErrorCode CheckpointWrite(Sim sim, TS ts);
// After the solve: prints how to resume when a signal stopped the run; *interrupted tells main.
PetscErrorCode CheckpointFinish(Sim sim, TS ts, PetscBool *interrupted);
PetscErrorCode CheckpointDestroy(Sim sim);
} // namespace mcsph
