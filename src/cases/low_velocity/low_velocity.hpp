#pragma once
// The low-velocity case's measurement (metrics.cpp), created for the scene its case.cpp builds.
#include "mcsph/case.hpp"

namespace mcsph {
PetscErrorCode LowVelocityMetricsCreate(Sim sim, const Scene &sc, Metrics **m);
} // namespace mcsph
