// The physics pipeline: which effects the scene calls for, the stages they contribute, and its view.
#include <cmath>
#include "mcsph/pipeline.hpp"
#include "mcsph/sim.hpp"
#include "mcsph/stages.hpp"

namespace mcsph {
const char *const        EffectNames[]     = {"body_force", "strength", "plasticity", "energy", "hold", NULL};
static const char *const EffectModeNames[] = {"auto", "on", "off", "EffectMode", "MCSPH_EFFECT_", NULL};

// The MCSPH step in the paper's order (section 5). Entries of an effect that is off are left out of the list; the two
// remedies outside MCSPH (README "Numerical stability") only when their option is on.
static const StageEntry MCSPHStages[] = {
  {"BodyForce",  "Eq. 22: v* = v(t - dt) + g dt",                                                     (int)Effect::BodyForce,  StageBodyForce                },
  {"ArtStress",  "not MCSPH: artificial stress (Monaghan 2000, Gray et al. 2001) into v*, e",         -1,                      StageRemedyArtificialStress   },
  {"Deviatoric", "Eq. 23.2: v** = v* + (1/rho) div S dt",                                             (int)Effect::Strength,   StageDeviatoric               },
  {"Hold",       "held bodies: v** = v_hold",                                                         (int)Effect::Hold,       StageHold                     },
  {"Geometry",   "Eq. 23.3: r* = r + v** dt and the kernel gradients on r*",                          -1,                      StagePredictedGeometry        },
  {"Continuity", "Eq. 24: rho* = rho - rho div v** dt",                                               -1,                      StageContinuity               },
  {"EOS",        "p = p(rho*, e) (Eqs. 30-32 or the material's EOS)",                                 -1,                      StageEOS                      },
  {"PressCorr",  "Eqs. 25.1-25.2: v(t) = v** - (1/rho) grad p dt",                                    -1,                      StagePressureCorrection       },
  {"ArtVisc",    "not MCSPH: artificial viscosity (Monaghan 1992, Eqs. 20-21) into v(t), e",          -1,                      StageRemedyArtificialViscosity},
  {"Hold",       "held bodies: v(t) = v_hold",                                                        (int)Effect::Hold,       StageHold                     },
  {"Position",   "Eq. 25.3: r(t) = r(t - dt) + dt/2 (v(t) + v(t - dt))",                              -1,                      StagePositionUpdate           },
  {"Energy",     "Eqs. 19, 26: e += dt (1/rho) sigma : grad v",                                       (int)Effect::Energy,     StageEnergy                   },
  {"Jaumann",    "Eqs. 27-29: S += dt (2 mu (eps' - tr eps'/3) + S Omega^T + Omega S)",               (int)Effect::Strength,   StageJaumann                  },
  {"Plasticity", "Eqs. 33-35: von Mises limit S -> f S",                                              (int)Effect::Plasticity, StagePlasticity               },
  {"Density",    "not the paper's Eq. 25.4: rho(t) = rho(t - dt) (1 - div((v(t) + v(t - dt))/2) dt)", -1,                      StageDensity                  },
};

PetscErrorCode PipelineSetUp(Sim sim)
{
  Pipeline   &pl                        = sim->pipeline;
  bool        needs[(int)Effect::Count] = {false, false, false, false, false};
  std::string who[(int)Effect::Count];
  PetscInt    mode[(int)Effect::Count] = {0, 0, 0, 0, 0};

  PetscFunctionBeginUser;
  auto add = [&](Effect e, const std::string &name) {
    needs[(int)e] = true;
    who[(int)e] += (who[(int)e].empty() ? "" : ", ") + name;
  };
  if (sim->scheme.g.x != 0.0 || sim->scheme.g.y != 0.0) add(Effect::BodyForce, "g is non-zero");
  // The MCSPH remedies put their work into e (Monaghan 2000 Eq. 4.12, Monaghan 1992 Eq. 4.4): they need the energy.
  const bool mcsph      = sim->scheme.type == SchemeType::MCSPH;
  const bool art_stress = mcsph && sim->scheme.art_stress_eps > 0.0, art_visc = mcsph && (sim->scheme.av_alpha > 0.0 || sim->scheme.av_beta > 0.0);
  for (const Body &b : sim->bodies) {
    if (b.material.HasStrength()) add(Effect::Strength, b.name);
    if (b.material.HasPlasticity()) add(Effect::Plasticity, b.name);
    if (eos::DependsOnEnergy(b.material.eos)) add(Effect::Energy, b.name);
    if (b.hold) add(Effect::Hold, b.name);
  }
  if (art_stress) add(Effect::Energy, "-mcsph_artificial_stress (its work)");
  if (art_visc) add(Effect::Energy, "-mcsph_av_alpha/-mcsph_av_beta (viscous heating)");
  static const char *const hint[] = {"set -mcsph_gravity 0,0", "make those bodies fluids with -mcsph_<body>_strength none", "make those bodies elastic with -mcsph_<body>_strength elastic", "their EOS depends on e: choose one that does not (-mcsph_<body>_eos linear -mcsph_<body>_gamma 0)", "release those bodies with -mcsph_<body>_hold 0"};
  static const char *const help[] = {"Body force, Eq. 22: auto (when g is non-zero), on or off", "Deviatoric strength, Eqs. 23 and 27-29: auto (bodies with a strength model), on or off", "von Mises plasticity, Eqs. 33-35: auto (elastic_plastic bodies), on or off", "Energy equation, Eqs. 19 and 26: auto (an EOS depends on e), on or off", "Held (fixed or prescribed-velocity) bodies: auto, on or off"};
  PetscOptionsBegin(sim->comm, NULL, "Effects of the pipeline (README \"Effects and the pipeline\")", "mcsph");
  for (int e = 0; e < (int)Effect::Count; e++) {
    char opt[64];
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-mcsph_effect_%s", EffectNames[e]));
    PetscCall(PetscOptionsEList(opt, help[e], "PipelineSetUp", EffectModeNames, 3, EffectModeNames[mode[e]], &mode[e], NULL));
  }
  PetscOptionsEnd();
  pl.why.assign((int)Effect::Count, "");
  for (int e = 0; e < (int)Effect::Count; e++) {
    PetscCheck(!(needs[e] && mode[e] == (PetscInt)EffectMode::Off), sim->comm, PETSC_ERR_ARG_INCOMP, "-mcsph_effect_%s off: the scene needs it (%s%s); %s", EffectNames[e], e == (int)Effect::BodyForce ? "" : "bodies: ", who[e].c_str(), hint[e]);
    pl.on[e]  = mode[e] == (PetscInt)EffectMode::On || (mode[e] == (PetscInt)EffectMode::Auto && needs[e]);
    pl.why[e] = needs[e] ? (e == (int)Effect::BodyForce ? who[e] : "bodies " + who[e]) : (pl.on[e] ? "forced on" : "not called for");
    if (needs[e] && mode[e] == (PetscInt)EffectMode::On) pl.why[e] += " (also forced on)";
  }
  PetscCheck(!pl.on[(int)Effect::Plasticity] || pl.on[(int)Effect::Strength], sim->comm, PETSC_ERR_ARG_INCOMP, "-mcsph_effect_plasticity on needs the strength effect (plasticity limits the deviatoric stress)");
  pl.has_S = pl.on[(int)Effect::Strength];
  pl.has_e = pl.on[(int)Effect::Energy];
  pl.stages.clear();
  if (sim->scheme.type == SchemeType::Conventional) PetscCall(ConventionalStages(sim, pl.stages));
  else
    for (const StageEntry &s : MCSPHStages) {
      if (s.effect >= 0 && !pl.on[s.effect]) continue;
      if (s.apply == StagePredictedGeometry && !sim->scheme.predicted_geometry) continue;
      if (s.apply == StageRemedyArtificialStress && !art_stress) continue;
      if (s.apply == StageDensity && sim->scheme.density_update != DensityUpdate::Motion) continue;
      if (s.apply == StageRemedyArtificialViscosity && !art_visc) continue;
      pl.stages.push_back(s);
    }
  PetscFunctionReturn(0);
}

PetscErrorCode PipelineApply(Sim sim, PetscReal dt)
{
  PetscFunctionBeginUser;
  for (const StageEntry &s : sim->pipeline.stages) {
    PetscCall(StageHaloRefresh(sim, s.apply)); // ghosts of the fields the stage reads at a neighbour (step.cpp)
    PetscCall((*s.apply)(sim, dt));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode PipelineView(Sim sim, PetscViewer viewer)
{
  const Pipeline &pl = sim->pipeline;
  std::string     fields;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer, "mcsph pipeline (case %s, %d bodies):\n", sim->case_name.c_str(), (int)sim->bodies.size()));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  for (int e = 0; e < (int)Effect::Count; e++) PetscCall(PetscViewerASCIIPrintf(viewer, "effect %-10s %-3s  %s\n", EffectNames[e], pl.on[e] ? "on" : "off", pl.why[e].c_str()));
  if (sim->scheme.type == SchemeType::Conventional) PetscCall(PetscViewerASCIIPrintf(viewer, "scheme conventional: stages, in order, run twice per step (predictor dt/2, corrector dt):\n"));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "stages, in order:\n"));
  if (sim->scheme.gradient_correction == GradientCorrection::Linear) PetscCall(PetscViewerASCIIPrintf(viewer, "  kernel gradient of every stage: corrected, B_i^-T grad_i W_ij (Bonet & Lok 1999), on r(t - dt) and on r* (event MCSPHGradCorrect)\n"));
  for (size_t k = 0; k < pl.stages.size(); k++) PetscCall(PetscViewerASCIIPrintf(viewer, "  stage %2d %-10s %s\n", (int)k + 1, pl.stages[k].name, pl.stages[k].equations));
  for (const auto &f : pl.fields) fields += (fields.empty() ? "" : " ") + f;
  PetscCall(PetscViewerASCIIPrintf(viewer, "fields: %s\n", fields.c_str()));
  for (const Body &b : sim->bodies) {
    const Material &m = b.material;
    PetscCall(PetscViewerASCIIPrintf(viewer, "body %s: material %s, eos %s, strength %s%s%s%s%s\n", b.name.c_str(), m.name.c_str(), EOSTypeNames[(int)m.eos.type], StrengthModelNames[(int)m.strength], m.HasStrength() ? "; strength" : "", m.HasPlasticity() ? ", plasticity" : "", eos::DependsOnEnergy(m.eos) ? "; p depends on e" : "", b.hold ? "; held" : ""));
  }
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(0);
}
} // namespace mcsph
