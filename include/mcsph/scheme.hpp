#pragma once
// Schemes: each a folder src/schemes/<name>/ with its stages and one registration line in src/schemes/registry.cpp,
// chosen by -mcsph_scheme through a PetscFunctionList. A scheme gives the stage list of a run (from its effects and
// options; pipeline.hpp) and the step that runs it.
#include <string>
#include <vector>
#include <petscsys.h>
#include "mcsph/pipeline.hpp"
#include "mcsph/registry.hpp"

namespace mcsph {
// -mcsph_scheme: the paper's three-step split (MCSPH, section 5) or the conventional SPH baseline it is compared
// with (Eqs. 14-16 with Monaghan artificial viscosity, Eqs. 20-21; src/schemes/conventional/).
enum class SchemeType {
  MCSPH        = 0,
  Conventional = 1
};

struct SchemeOps {
  SchemeType  type               = SchemeType::MCSPH;
  const char *description        = "";
  PetscReal   default_cfl        = 0.05;  // the CFL number unless -mcsph_cfl is given
  PetscInt    passes             = 1;     // times the stage list runs per step (PipelineView says so)
  const char *passes_view        = "";    // what the passes are
  bool        viscous_step_limit = false; // the step limit adds the viscosity's signal speed from the last step
  // The stages of a run in the order they run, from the effects the scene calls for and the scheme's options.
  PetscErrorCode (*stages)(_p_Sim *, std::vector<Stage> &)                   = nullptr;
  // One step of size dt from t (collective): neighbours, the stages, the finiteness check. *ok false on a
  // non-finite value, with the run's diverged message naming the field, particle, position and time.
  PetscErrorCode (*step)(_p_Sim *, PetscReal t, PetscReal dt, PetscBool *ok) = nullptr;
};
using SchemeRegistry = Registry<SchemeOps, SchemeType>;

// Idempotent: registers every scheme of src/schemes/ (emptied by PetscFinalize).
PetscErrorCode SchemeRegisterAll(void);
PetscErrorCode SchemeRegister(const char name[], SchemeRegistry::SetFn create, const char description[]);
PetscErrorCode SchemeGetRegistry(const SchemeRegistry **reg); // registers all first

// Each scheme's setter (its folder's scheme.cpp).
PetscErrorCode SchemeCreate_MCSPH(SchemeOps *ops);
PetscErrorCode SchemeCreate_Conventional(SchemeOps *ops);
} // namespace mcsph
