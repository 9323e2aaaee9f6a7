#include "mcsph/log.hpp"

namespace mcsph {
PetscClassId  MCSPH_CLASSID;
PetscLogEvent MCSPH_Neighbours, MCSPH_Geometry, MCSPH_BodyForce, MCSPH_Deviatoric, MCSPH_Continuity, MCSPH_EOS, MCSPH_PressureCorrection, MCSPH_PositionUpdate, MCSPH_Energy, MCSPH_Jaumann, MCSPH_Plasticity, MCSPH_Migrate, MCSPH_StableStep, MCSPH_FiniteCheck, MCSPH_Monitor, MCSPH_Output, MCSPH_ArtificialStress, MCSPH_ArtificialViscosity;

PetscErrorCode LogRegisterAll()
{
  static PetscBool done = PETSC_FALSE;
  PetscFunctionBeginUser;
  if (done) PetscFunctionReturn(0);
  done = PETSC_TRUE;
  PetscCall(PetscClassIdRegister("MCSPH", &MCSPH_CLASSID));
  PetscCall(PetscLogEventRegister("MCSPHNeighbours", MCSPH_CLASSID, &MCSPH_Neighbours));
  PetscCall(PetscLogEventRegister("MCSPHGeometry", MCSPH_CLASSID, &MCSPH_Geometry));
  PetscCall(PetscLogEventRegister("MCSPHBodyForce", MCSPH_CLASSID, &MCSPH_BodyForce));
  PetscCall(PetscLogEventRegister("MCSPHArtStress", MCSPH_CLASSID, &MCSPH_ArtificialStress));
  PetscCall(PetscLogEventRegister("MCSPHDeviatoric", MCSPH_CLASSID, &MCSPH_Deviatoric));
  PetscCall(PetscLogEventRegister("MCSPHContinuity", MCSPH_CLASSID, &MCSPH_Continuity));
  PetscCall(PetscLogEventRegister("MCSPHEOS", MCSPH_CLASSID, &MCSPH_EOS));
  PetscCall(PetscLogEventRegister("MCSPHPressCorr", MCSPH_CLASSID, &MCSPH_PressureCorrection));
  PetscCall(PetscLogEventRegister("MCSPHArtVisc", MCSPH_CLASSID, &MCSPH_ArtificialViscosity));
  PetscCall(PetscLogEventRegister("MCSPHPosition", MCSPH_CLASSID, &MCSPH_PositionUpdate));
  PetscCall(PetscLogEventRegister("MCSPHEnergy", MCSPH_CLASSID, &MCSPH_Energy));
  PetscCall(PetscLogEventRegister("MCSPHJaumann", MCSPH_CLASSID, &MCSPH_Jaumann));
  PetscCall(PetscLogEventRegister("MCSPHPlasticity", MCSPH_CLASSID, &MCSPH_Plasticity));
  PetscCall(PetscLogEventRegister("MCSPHMigrate", MCSPH_CLASSID, &MCSPH_Migrate));
  PetscCall(PetscLogEventRegister("MCSPHStableStep", MCSPH_CLASSID, &MCSPH_StableStep));
  PetscCall(PetscLogEventRegister("MCSPHFiniteCheck", MCSPH_CLASSID, &MCSPH_FiniteCheck));
  PetscCall(PetscLogEventRegister("MCSPHMonitor", MCSPH_CLASSID, &MCSPH_Monitor));
  PetscCall(PetscLogEventRegister("MCSPHOutput", MCSPH_CLASSID, &MCSPH_Output));
  PetscFunctionReturn(0);
}
} // namespace mcsph
