// The contact SPH scheme (Parshikov & Medin, J. Comput. Phys. 180 (2002) 358) as a scheme (scheme.hpp): the
// conventional scheme's state, update and midpoint predictor-corrector step (src/schemes/conventional/), with every
// pair term taken from the contact of a Riemann problem on the pair's axis (stages.cpp, riemann_terms.hpp) and no
// artificial viscosity.
#include "mcsph/log.hpp"
#include "mcsph/scheme.hpp"
#include "mcsph/stages.hpp"

namespace mcsph {
namespace {
bool ReconstructOn(const _p_Sim *sim)
{
  return sim->scheme.contact_reconstruction == ContactReconstruction::Linear;
}
bool ArtStressOn(const _p_Sim *sim)
{
  return sim->scheme.art_stress_eps > 0.0;
}
bool VariableHOn(const _p_Sim *sim)
{
  return sim->scheme.smoothing_length == SmoothingLength::Density;
}

using namespace field;
using G         = Ghost;
const int kCore = -1;

// The records, as the conventional scheme's (src/schemes/conventional/scheme.cpp).
// clang-format off
const Stage ContactStages[] = {
  {"Geometry", "kernel gradients on the pass's positions (r(t), then r(t + dt/2))",
   &MCSPH_Geometry, kCore,
   /* reads */ {x, h}, /* writes */ {}, /* ghost reads */ {G::x, G::h},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvGeometry},
  {"EOS", "p = p(rho, e) (Eqs. 30-32 or the material's EOS)",
   &MCSPH_EOS, kCore,
   /* reads */ {rho, body}, /* writes */ {p}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ nullptr,
   StageEOS, nullptr,
   /* with energy */ {{Effect::Energy, {e}, {}, {}}}},
  {"Slopes", "standard gradients of v and sigma (Eqs. 7-8), owned and ghost: the slopes of the reconstruction",
   &MCSPH_ContactSlopes, kCore,
   /* reads */ {m, rho, v, p}, /* writes */ {}, /* ghost reads */ {G::v, G::rho, G::p},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "contact",
   StageContactSlopes, ReconstructOn,
   /* with strength */ {{Effect::Strength, {S}, {}, {G::S}}}},
  {"Contacts", "Parshikov & Medin 2002: U*, P* of each pair's Riemann problem in drho/dt, dv/dt, de/dt, L",
   &MCSPH_ContactRates, kCore,
   /* reads */ {x, m, rho, p, v, body}, /* writes */ {}, /* ghost reads */ {G::x, G::v, G::rho, G::p},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageContactRates, nullptr,
   /* with strength, energy */ {{Effect::Strength, {S}, {}, {G::S}}, {Effect::Energy, {e}, {}, {G::e}}}},
  {"ArtStress", "Monaghan 2000, Gray et al. 2001: artificial stress in the momentum and energy sums",
   &MCSPH_ArtificialStress, kCore,
   /* reads */ {x, v, m, h, rho, p}, /* writes */ {}, /* ghost reads */ {G::x, G::v, G::rho, G::p},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageArtificialStress, ArtStressOn,
   /* with strength */ {{Effect::Strength, {S}, {}, {G::S}}}},
  {"ConvUpdate", "q = q(t) + tau f (midpoint predictor-corrector), Jaumann rate Eqs. 27-29, body force",
   &MCSPH_ConvUpdate, kCore,
   /* reads */ {x, v, rho, body}, /* writes */ {x, v, rho}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvUpdate, nullptr,
   /* with strength, energy */ {{Effect::Strength, {S}, {S}, {}}, {Effect::Energy, {e}, {e}, {}}}},
  {"Hold", "held bodies: v = v_hold, x = x(t) + tau v_hold",
   &MCSPH_Hold, (int)Effect::Hold,
   /* reads */ {body}, /* writes */ {x, v}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ "conv",
   StageConvHold},
  {"Plasticity", "Eqs. 33-35: von Mises limit S -> f S",
   &MCSPH_Plasticity, (int)Effect::Plasticity,
   /* reads */ {S, body}, /* writes */ {S}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ nullptr,
   StagePlasticity},
  {"SmoothLen", "h = hdx (m/rho)^(1/2) of the pass's density (Monaghan 2005 section 2.5)",
   &MCSPH_SmoothingLength, kCore,
   /* reads */ {m, rho}, /* writes */ {h}, /* ghost reads */ {},
   /* consumes */ {}, /* produces */ {}, /* own scratch */ nullptr,
   StageSmoothingLength, VariableHOn},
};
// clang-format on

PetscErrorCode ContactStageList(Sim sim, std::vector<Stage> &stages)
{
  PetscFunctionBeginUser;
  PetscCheck(sim->scheme.av_alpha == 0.0 && sim->scheme.av_beta == 0.0, sim->comm, PETSC_ERR_ARG_INCOMP,
             "-mcsph_scheme contact has no artificial viscosity (its dissipation is the Riemann problem's): "
             "-mcsph_av_alpha and -mcsph_av_beta must stay 0");
  stages.clear();
  for (const Stage &s : ContactStages) {
    if (s.effect >= 0 && !sim->pipeline.on[s.effect]) continue;
    if (s.when && !s.when(sim)) continue;
    stages.push_back(s);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ContactView(Sim sim, PetscViewer viewer)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerASCIIPrintf(viewer,
                                   "  contact SPH (Parshikov & Medin 2002): acoustic Riemann problem on each pair axis, "
                                   "reconstruction %s, no artificial viscosity, artificial stress eps %g; midpoint "
                                   "predictor-corrector\n",
                                   ReconstructOn(sim) ? "linear (minmod)" : "none", (double)sim->scheme.art_stress_eps));
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode SchemeCreate_Contact(SchemeOps *ops)
{
  SchemeOps conv;
  PetscFunctionBeginUser;
  PetscCall(SchemeCreate_Conventional(&conv)); // the step it shares: state, passes, update
  ops->create      = SchemeCreate_Contact;
  ops->description = "Parshikov & Medin 2002: each pair through a Riemann problem on its axis, no viscosity";
  ops->default_cfl = conv.default_cfl;
  ops->passes      = conv.passes;
  ops->passes_view = conv.passes_view;
  ops->own_options = {
    {"-mcsph_contact_reconstruction", "the states at the contact"}
  };
  ops->no_restart = conv.no_restart;
  ops->stages     = ContactStageList;
  ops->step       = conv.step;
  ops->view       = ContactView;
  PetscFunctionReturn(0);
}
} // namespace mcsph
