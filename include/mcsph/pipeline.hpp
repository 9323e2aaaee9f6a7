#pragma once
// The physics pipeline (README "Effects and the pipeline"): the step is assembled at set-up from the effects the
// scene calls for. Each effect is a named piece of the MCSPH step with its own stages, log events and swarm fields;
// an effect that is not called for runs no stage, registers no field and costs no time.
#include <string>
#include <vector>
#include <petscsys.h>

namespace mcsph {
struct _p_Sim;

enum class Effect {
  BodyForce  = 0, // Eq. 22, when g is non-zero
  Strength   = 1, // Eq. 23 (div S) and Eqs. 27-29 (Jaumann), for bodies with a strength model; field S
  Plasticity = 2, // Eqs. 33-35, for elastic_plastic bodies
  Energy     = 3, // Eqs. 19, 26, when an EOS depends on e (or asked for); field e
  Hold       = 4, // fixed or prescribed-velocity bodies (boundary holds)
  Count      = 5
};
extern const char *const EffectNames[]; // body_force, strength, plasticity, energy, hold

// -mcsph_effect_<name>: auto (what the scene calls for), on (forced, e.g. to measure its cost) or off (an error
// when the scene needs the effect).
enum class EffectMode {
  Auto = 0,
  On   = 1,
  Off  = 2
};

typedef PetscErrorCode (*StageFn)(_p_Sim *, PetscReal dt);

struct StageEntry {
  const char *name;      // the stage (its log event is MCSPH<name>)
  const char *equations; // paper equations it implements
  int         effect;    // the Effect it belongs to, or -1 for the core of the split (always present)
  StageFn     apply;
};

struct Pipeline {
  bool                     on[(int)Effect::Count] = {false, false, false, false, false};
  bool                     has_S = false, has_e = false; // registered swarm fields
  std::vector<StageEntry>  stages;                       // in the order they run
  std::vector<std::string> fields;                       // swarm fields registered (SwarmCreate)
  std::vector<std::string> why;                          // per effect: what in the scene called for it
};

// Decides the effects from the scene's bodies and g and the -mcsph_effect_* options, and lists the stages. Needs
// sim->bodies; runs before the swarm is created.
PetscErrorCode PipelineSetUp(_p_Sim *sim);
// Runs the stages in order.
PetscErrorCode PipelineApply(_p_Sim *sim, PetscReal dt);
// Prints the pipeline: effects (on/off and why), stages in order, fields registered, effects per body.
PetscErrorCode PipelineView(_p_Sim *sim, PetscViewer viewer);
} // namespace mcsph
