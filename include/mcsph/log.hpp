#pragma once
// Log events, one per MCSPH stage and per supporting operation, declared in one place (src/core/log.cpp) so that
// -log_view shows what every effect costs.
#include <petsclog.h>

namespace mcsph {
extern PetscClassId  MCSPH_CLASSID;
extern PetscLogEvent MCSPH_Neighbours, MCSPH_Geometry, MCSPH_BodyForce, MCSPH_Deviatoric, MCSPH_Continuity, MCSPH_EOS, MCSPH_PressureCorrection, MCSPH_PositionUpdate, MCSPH_Energy, MCSPH_Jaumann, MCSPH_Plasticity, MCSPH_Migrate, MCSPH_StableStep, MCSPH_FiniteCheck, MCSPH_Monitor, MCSPH_Output, MCSPH_ArtificialStress, MCSPH_ArtificialViscosity;
PetscErrorCode       LogRegisterAll();
} // namespace mcsph
