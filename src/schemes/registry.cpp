// The scheme registry (scheme.hpp): one line per scheme.
#include <cstring>
#include <string>
#include "mcsph/scheme.hpp"

namespace mcsph {
PetscFunctionList SchemeList = nullptr;

PetscErrorCode SchemeRegister(const char name[], SchemeCreateFn create)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFunctionListAdd(&SchemeList, name, create));
  PetscFunctionReturn(0);
}

// Every scheme, once: adding one is a folder and a line here.
static const struct {
  const char    *name;
  SchemeCreateFn create;
} Schemes[] = {
  {"mcsph",        SchemeCreate_MCSPH       },
  {"conventional", SchemeCreate_Conventional},
};

static PetscErrorCode SchemeFinalizePackage()
{
  PetscFunctionBeginUser;
  PetscCall(PetscFunctionListDestroy(&SchemeList));
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeRegisterAll(void)
{
  PetscFunctionBeginUser;
  if (SchemeList) PetscFunctionReturn(0);
  PetscCall(PetscRegisterFinalize(SchemeFinalizePackage)); // the list goes with PetscFinalize, as PETSc's own do
  for (const auto &s : Schemes) PetscCall(SchemeRegister(s.name, s.create));
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeListNames(std::string *names)
{
  PetscFunctionBeginUser;
  names->clear();
  for (const auto &s : Schemes) *names += std::string(names->empty() ? "" : " ") + s.name;
  PetscFunctionReturn(0);
}

PetscErrorCode SchemeCreate(MPI_Comm comm, const char name[], SchemeOps *ops)
{
  SchemeCreateFn create = nullptr;

  PetscFunctionBeginUser;
  PetscCall(SchemeRegisterAll());
  PetscCall(PetscFunctionListFind(SchemeList, name, &create));
  if (!create) {
    std::string names;
    PetscCall(SchemeListNames(&names));
    SETERRQ(comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown -mcsph_scheme %s; the schemes are: %s", name, names.c_str());
  }
  *ops = SchemeOps();
  PetscCall((*create)(ops));
  for (const auto &s : Schemes)
    if (!strcmp(s.name, name)) ops->name = s.name;
  PetscFunctionReturn(0);
}
} // namespace mcsph
