// The scheme registry (scheme.hpp): one line per scheme.
#include "mcsph/scheme.hpp"

namespace mcsph {
static SchemeRegistry Schemes("scheme", [](const SchemeOps &ops) { return ops.type; });

static PetscErrorCode SchemeFinalizePackage()
{
  PetscFunctionBeginUser;
  PetscCall(Schemes.Destroy());
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeRegister(const char name[], SchemeRegistry::SetFn create, const char description[])
{
  PetscFunctionBeginUser;
  PetscCall(Schemes.Add(name, create, description));
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeRegisterAll(void)
{
  PetscFunctionBeginUser;
  if (!Schemes.Empty()) PetscFunctionReturn(0);
  PetscCall(PetscRegisterFinalize(SchemeFinalizePackage)); // the list goes with PetscFinalize, as PETSc's own do
  PetscCall(SchemeRegister("mcsph", SchemeCreate_MCSPH, "the paper's three-step split, section 5"));
  PetscCall(SchemeRegister("conventional", SchemeCreate_Conventional,
                           "Eqs. 14-16 with artificial viscosity, midpoint predictor-corrector"));
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeGetRegistry(const SchemeRegistry **reg)
{
  PetscFunctionBeginUser;
  PetscCall(SchemeRegisterAll());
  *reg = &Schemes;
  PetscFunctionReturn(0);
}
} // namespace mcsph
