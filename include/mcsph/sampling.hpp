#pragma once
// Kernel smoothing of one quantity over the particles of one body (metrics use it so that a single particle's
// noise is not read as a peak).
#include <vector>
#include "mcsph/sim.hpp"

namespace mcsph {
enum class SmoothedQuantity {
  Pressure,
  SigmaXX
};
// out[i]: the Shepard-normalised kernel average over body's particles; support[i]: sum_j V_j W_ij (about 1 in the
// bulk, below 1/2 for a particle that has lost half its neighbourhood: a free-flying fragment).
PetscErrorCode SmoothOverBody(Sim sim, PetscInt body, SmoothedQuantity q, std::vector<PetscReal> &out,
                              std::vector<PetscReal> *support = nullptr);
} // namespace mcsph
