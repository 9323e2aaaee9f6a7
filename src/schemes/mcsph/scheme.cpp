// The MCSPH scheme (paper section 5): its stages in the paper's order, each a declared record (pipeline.hpp), and
// its registration. Entries of an effect that is off are left out; the remedies outside MCSPH, the predicted
// geometry and the motion density update only when their option asks for them.
#include "mcsph/log.hpp"
#include "mcsph/scheme.hpp"
#include "mcsph/stages.hpp"

namespace mcsph {
namespace {
bool ArtStressOn(const _p_Sim *sim)
{
  return sim->scheme.art_stress_eps > 0.0;
}
bool ArtViscOn(const _p_Sim *sim)
{
  return sim->scheme.av_alpha > 0.0 || sim->scheme.av_beta > 0.0;
}
bool PredictedGeometryOn(const _p_Sim *sim)
{
  return sim->scheme.predicted_geometry;
}
bool DensityMotionOn(const _p_Sim *sim)
{
  return sim->scheme.density_update == DensityUpdate::Motion;
}

using namespace field;
using G = Ghost;
const int kCore = -1;

// name, equations, event, effect, reads, writes, ghost reads, consumes, produces, own scratch, apply, when
const Stage MCSPHStages[] = {
  {"BodyForce",  "Eq. 22: v* = v(t - dt) + g dt", &MCSPH_BodyForce, (int)Effect::BodyForce, {v}, {v_star}, {}, {}, {}, nullptr, StageBodyForce},
  {"ArtStress", "not MCSPH: artificial stress (Monaghan 2000, Gray et al. 2001) into v*, e", &MCSPH_ArtificialStress, kCore, {v_star, e}, {v_star, e}, {G::x, G::v_star, G::rho, G::p}, {}, {"remedy_b"}, "art_stress", StageRemedyArtificialStress, ArtStressOn},
  {"Deviatoric", "Eq. 23.2: v** = v* + (1/rho) div S dt", &MCSPH_Deviatoric, (int)Effect::Strength, {v_star}, {v_star}, {G::rho, G::S}, {}, {"Sr_n"}, "deviatoric", StageDeviatoric},
  {"Hold", "held bodies: v** = v_hold", &MCSPH_Hold, (int)Effect::Hold, {body}, {v_star}, {}, {}, {}, nullptr, StageHoldStar},
  {"Geometry", "Eq. 23.3: r* = r + v** dt and the kernel gradients on r*", &MCSPH_Geometry, kCore, {}, {x_star}, {G::x, G::v_star, G::rho}, {}, {"Binv"}, nullptr, StagePredictedGeometry, PredictedGeometryOn},
  {"Continuity", "Eq. 24: rho* = rho - rho div v** dt", &MCSPH_Continuity, kCore, {rho}, {rho}, {G::v_star, G::rho}, {}, {"divv"}, "continuity", StageContinuity},
  {"EOS", "p = p(rho*, e) (Eqs. 30-32 or the material's EOS)", &MCSPH_EOS, kCore, {rho, body}, {p}, {}, {}, {}, nullptr, StageEOS},
  {"PressCorr", "Eqs. 25.1-25.2: v(t) = v** - (1/rho) grad p dt", &MCSPH_PressureCorrection, kCore, {v_star}, {v}, {G::rho, G::p}, {}, {"pr"}, "pressure_correction", StagePressureCorrection},
  {"ArtVisc", "not MCSPH: artificial viscosity (Monaghan 1992, Eqs. 20-21) into v(t), e", &MCSPH_ArtificialViscosity, kCore, {v, e}, {v, e}, {G::x, G::v, G::rho, G::e}, {}, {"remedy_b", "av_signal"}, "art_visc", StageRemedyArtificialViscosity, ArtViscOn},
  {"Hold", "held bodies: v(t) = v_hold", &MCSPH_Hold, (int)Effect::Hold, {body}, {v}, {}, {}, {}, nullptr, StageHoldNew},
  {"Position", "Eq. 25.3: r(t) = r(t - dt) + dt/2 (v(t) + v(t - dt))", &MCSPH_PositionUpdate, kCore, {v, v_prev}, {x}, {}, {"xstart"}, {}, nullptr, StagePositionUpdate},
  {"Energy", "Eqs. 19, 26: e += dt (1/rho) sigma : grad v", &MCSPH_Energy, (int)Effect::Energy, {e}, {e}, {G::v, G::v_prev}, {"Sr_n", "pr", "remedy_b"}, {}, "energy", StageEnergy},
  {"Jaumann", "Eqs. 27-29: S += dt (2 mu (eps' - tr eps'/3) + S Omega^T + Omega S)", &MCSPH_Jaumann, (int)Effect::Strength, {S, body}, {S}, {G::rho, G::v_star, G::v}, {}, {}, "jaumann", StageJaumann},
  {"Plasticity", "Eqs. 33-35: von Mises limit S -> f S", &MCSPH_Plasticity, (int)Effect::Plasticity, {S, body}, {S}, {}, {}, {}, nullptr, StagePlasticity},
  {"Density", "not the paper's Eq. 25.4: rho(t) = rho(t - dt) (1 - div((v(t) + v(t - dt))/2) dt)", &MCSPH_Density, kCore, {rho}, {rho}, {G::rho, G::v, G::v_prev}, {"rho_n"}, {}, "density", StageDensity, DensityMotionOn},
};

PetscErrorCode MCSPHStageList(Sim sim, std::vector<Stage> &stages)
{
  PetscFunctionBeginUser;
  stages.clear();
  for (const Stage &s : MCSPHStages) {
    if (s.effect >= 0 && !sim->pipeline.on[s.effect]) continue;
    if (s.when && !s.when(sim)) continue;
    stages.push_back(s);
  }
  PetscFunctionReturn(0);
}
} // namespace

PetscErrorCode SchemeCreate_MCSPH(SchemeOps *ops)
{
  PetscFunctionBeginUser;
  ops->type        = SchemeType::MCSPH;
  ops->description = "the paper's three-step split (section 5)";
  ops->default_cfl = 0.05;
  ops->passes      = 1;
  ops->stages      = MCSPHStageList;
  ops->step        = SimStep;
  PetscFunctionReturn(0);
}
} // namespace mcsph
