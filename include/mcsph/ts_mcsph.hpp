#pragma once
// TS owns the clock: a TS type "mcsph" whose step is one MCSPH step (SimStep) of the CFL-limited or fixed size.
#include <petscts.h>
#include "mcsph/sim.hpp"

namespace mcsph {
// Creates the TS with type mcsph, time origin -t_contact (so -ts_max_time is the time after first contact), the
// case's end time, and TSSetFromOptions. -ts_dt fixes the step (no CFL adaptivity).
// Needs the scene (SimSetUpScene), not the particles; sets sim->t_stop from the TS's end time.
PetscErrorCode TSCreateMCSPH(Sim sim, TS *ts);
// Once the particles exist: the initial CFL-limited step (or the check of a fixed one against it).
PetscErrorCode TSSetUpMCSPH(Sim sim, TS ts);
} // namespace mcsph
