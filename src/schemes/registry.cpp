// The scheme registry (scheme.hpp): one line per scheme.
#include <cstring>
#include "mcsph/scheme.hpp"

namespace mcsph {
static SchemeRegistry Schemes("scheme", [](const SchemeOps &ops) { return ops.create; });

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

const char *SchemeName(const SchemeOps &ops)
{
  const SchemeRegistry *reg = nullptr;
  if (SchemeGetRegistry(&reg) || !reg) return "?";
  const char *name = reg->NameOf(ops);
  return name ? name : "?";
}

PetscErrorCode SchemeCheckOptions(MPI_Comm comm, const SchemeOps &ops)
{
  const SchemeRegistry *reg;
  PetscFunctionBeginUser;
  PetscCall(SchemeGetRegistry(&reg));
  for (const std::string &name : reg->List()) {
    SchemeOps other;
    PetscCall(reg->Set(name.c_str(), "", &other));
    for (const SchemeOption &o : other.own_options) {
      bool mine = false;
      for (const SchemeOption &q : ops.own_options) mine = mine || !strcmp(q.name, o.name);
      PetscBool given;
      PetscCall(PetscOptionsHasName(NULL, NULL, o.name, &given));
      PetscCheck(mine || !given, comm, PETSC_ERR_ARG_INCOMP,
                 "%s belongs to -mcsph_scheme %s (%s); -mcsph_scheme %s does not read it", o.name, name.c_str(), o.what,
                 SchemeName(ops));
    }
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
