#pragma once
// The planar impact's measurement (metrics.cpp), created for the scene its case.cpp builds.
#include "mcsph/case.hpp"

namespace mcsph {
PetscErrorCode PlateImpactMetricsCreate(Sim sim, const Scene &sc, PetscReal contact_face, Metrics **m);
} // namespace mcsph
