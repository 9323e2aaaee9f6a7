// Equation-of-state registry (-mcsph_<body>_eos, eos= in the material table): a name and a setter for each EOS of
// eos.hpp.
#include "mcsph/registry.hpp"

namespace mcsph {
static EOSRegistry eos_registry("eos", [](const eos::Model &m) { return m.type; });

static PetscErrorCode EOSSet_MieGruneisen(eos::Model *m)
{
  PetscFunctionBeginUser;
  m->type = eos::Type::MieGruneisen;
  PetscFunctionReturn(0);
}

static PetscErrorCode EOSSet_Linear(eos::Model *m)
{
  PetscFunctionBeginUser;
  m->type = eos::Type::Linear;
  PetscFunctionReturn(0);
}

static PetscErrorCode EOSSet_IdealGas(eos::Model *m)
{
  PetscFunctionBeginUser;
  m->type = eos::Type::IdealGas;
  PetscFunctionReturn(0);
}

static PetscErrorCode EOSFinalizePackage()
{
  PetscFunctionBeginUser;
  PetscCall(eos_registry.Destroy());
  PetscFunctionReturn(0);
}

PetscErrorCode EOSRegister(const char name[], EOSRegistry::SetFn set, const char description[])
{
  PetscFunctionBeginUser;
  PetscCall(EOSRegisterAll());
  PetscCall(eos_registry.Add(name, set, description));
  PetscFunctionReturn(0);
}

PetscErrorCode EOSRegisterAll()
{
  PetscFunctionBeginUser;
  if (!eos_registry.Empty()) PetscFunctionReturn(0);
  PetscCall(PetscRegisterFinalize(EOSFinalizePackage));
  // The first is the default of a material that names no EOS.
  PetscCall(eos_registry.Add("mie_gruneisen", EOSSet_MieGruneisen, "Eqs. 30-32"));
  PetscCall(eos_registry.Add("linear", EOSSet_Linear, "c0^2 (rho - rho0) + Gamma rho0 e"));
  PetscCall(eos_registry.Add("ideal_gas", EOSSet_IdealGas, "(gas_gamma - 1) rho e"));
  PetscFunctionReturn(0);
}

PetscErrorCode EOSGetRegistry(const EOSRegistry **reg)
{
  PetscFunctionBeginUser;
  PetscCall(EOSRegisterAll());
  *reg = &eos_registry;
  PetscFunctionReturn(0);
}

const char *EOSTypeName(eos::Type type)
{
  eos::Model m;
  m.type = type;
  if (EOSRegisterAll()) return "?";
  const char *name = eos_registry.NameOf(m);
  return name ? name : "?";
}
} // namespace mcsph
