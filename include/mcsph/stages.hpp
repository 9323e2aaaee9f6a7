#pragma once
// The MCSPH stages (paper section 5), each a swarm field operation with its own log event. They run in the
// paper's order from SimStep (src/stages/step.cpp); the pure pair math is in stages/pair_terms.hpp.
#include "mcsph/sim.hpp"

namespace mcsph {
PetscErrorCode StageBodyForce(Sim sim, PetscReal dt);           // Eq. 22: v* = v(t - dt) + g dt
PetscErrorCode StageArtificialStress(Sim sim, PetscReal dt);    // not MCSPH: Monaghan 2000 / Gray et al. 2001, off by default
PetscErrorCode StageDeviatoric(Sim sim, PetscReal dt);          // Eq. 23: v** = v* + (1/rho) div S dt, r* = r + v** dt
PetscErrorCode StageContinuity(Sim sim, PetscReal dt);          // Eq. 24: rho* = rho - rho div v** dt
PetscErrorCode StageEOS(Sim sim);                               // Eqs. 30-32: P = P(rho*, e)
PetscErrorCode StagePressureCorrection(Sim sim, PetscReal dt);  // Eq. 25.1-25.2: v(t) = v** - (1/rho) grad P dt
PetscErrorCode StageArtificialViscosity(Sim sim, PetscReal dt); // not MCSPH: Monaghan 1992 Eq. 4.1, off by default
PetscErrorCode StagePositionUpdate(Sim sim, PetscReal dt);      // Eq. 25.3: r(t) = r(t - dt) + dt/2 (v(t) + v(t - dt))
PetscErrorCode StageEnergy(Sim sim, PetscReal dt);              // Eqs. 19, 26 with Eq. 16: e += dt (1/rho) sigma : grad v
PetscErrorCode StageJaumann(Sim sim, PetscReal dt);             // Eqs. 27-29 (plane strain: S_zz with eps_zz = 0)
PetscErrorCode StagePlasticity(Sim sim);                        // Eqs. 33-35 von Mises limit
PetscErrorCode StageCheckFinite(Sim sim, PetscReal t, PetscBool *ok);
} // namespace mcsph
