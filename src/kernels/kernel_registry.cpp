// Kernel registry (-mcsph_kernel): a name and a setter for each kernel of include/mcsph/kernels/.
#include "mcsph/registry.hpp"

namespace mcsph {
static KernelRegistry kernel_registry("kernel", [](const KernelType &k) { return k; });

static PetscErrorCode KernelSet_CubicSpline(KernelType *k)
{
  PetscFunctionBeginUser;
  *k = KernelType::CubicSpline;
  PetscFunctionReturn(0);
}

static PetscErrorCode KernelSet_WendlandC2(KernelType *k)
{
  PetscFunctionBeginUser;
  *k = KernelType::WendlandC2;
  PetscFunctionReturn(0);
}

static PetscErrorCode KernelFinalizePackage()
{
  PetscFunctionBeginUser;
  PetscCall(kernel_registry.Destroy());
  PetscFunctionReturn(0);
}

PetscErrorCode KernelRegister(const char name[], KernelRegistry::SetFn set, const char description[])
{
  PetscFunctionBeginUser;
  PetscCall(KernelRegisterAll());
  PetscCall(kernel_registry.Add(name, set, description));
  PetscFunctionReturn(0);
}

PetscErrorCode KernelRegisterAll()
{
  PetscFunctionBeginUser;
  if (!kernel_registry.Empty()) PetscFunctionReturn(0);
  PetscCall(PetscRegisterFinalize(KernelFinalizePackage));
  PetscCall(kernel_registry.Add("cubic_spline", KernelSet_CubicSpline, "paper Eq. 6"));
  PetscCall(kernel_registry.Add("wendland_c2", KernelSet_WendlandC2, "no pairing instability"));
  PetscFunctionReturn(0);
}

PetscErrorCode KernelGetRegistry(const KernelRegistry **reg)
{
  PetscFunctionBeginUser;
  PetscCall(KernelRegisterAll());
  *reg = &kernel_registry;
  PetscFunctionReturn(0);
}
} // namespace mcsph
