#pragma once
// The stages of the schemes, each a swarm field operation declared by a record (pipeline.hpp) in its scheme's stage
// list: src/schemes/mcsph/ (paper section 5), src/schemes/conventional/, and the stages both use (src/stages/: EOS,
// plasticity). The pure pair math is in stages/pair_terms.hpp and stages/conventional_terms.hpp.
#include <algorithm>
#include "mcsph/sim.hpp"
#include "mcsph/scheme.hpp"

namespace mcsph {
// Every stage has the signature of StageFn (pipeline.hpp) so that the pipeline lists them.
PetscErrorCode StageBodyForce(Sim sim, PetscReal dt); // Eq. 22: v* = v(t - dt) + g dt
// Remedies outside MCSPH, off by default (docs/stability.md, "Remedies"); the pipeline lists them when their option
// is on.
PetscErrorCode StageRemedyArtificialStress(Sim sim, PetscReal dt); // Monaghan 2000 / Gray et al. 2001, after Eq. 22
PetscErrorCode StageRemedyArtificialViscosity(Sim       sim,
                                              PetscReal dt);  // Monaghan 1992 Eq. 4.1 (Eqs. 20-21), after Eq. 25.2
PetscErrorCode StageDeviatoric(Sim sim, PetscReal dt);        // Eq. 23.2: v** = v* + (1/rho) div S dt
PetscErrorCode StageHoldStar(Sim sim, PetscReal dt);          // held bodies: v** = v_hold
PetscErrorCode StageHoldNew(Sim sim, PetscReal dt);           // held bodies: v(t) = v_hold
PetscErrorCode StagePredictedGeometry(Sim sim, PetscReal dt); // Eq. 23.3: r* = r + v** dt, kernel gradients on r*
// Collective. -mcsph_gradient_correction linear: replaces g's kernel gradients (on positions x, owned and ghost) by
// each particle's corrected one, B_i^-T grad_i W_ij in g.gradW and B_j^-T grad_i W_ij in g.gradWj
// (src/schemes/mcsph/gradient_correction.cpp).
PetscErrorCode PairGeometryCorrect(Sim sim, const Vec2 *x, PairGeometry &g);
// A remedy's pair bracket b of pair k (a_i += m_j b, a_j -= m_i b) kept for StageEnergy to book with the energy
// velocity.
inline void    RemedyBracketAdd(Sim sim, size_t k, Vec2 b)
{
  std::vector<Vec2> &rb = sim->scratch.step.remedy_b;
  if (rb.empty()) {
    ResizeDiscard(rb, sim->particles->geom_n.i.size());
    std::fill(rb.begin(), rb.end(), Vec2{0.0, 0.0});
  }
  rb[k] = rb[k] + b;
}
// The positions of the split's second geometry, on which continuity, the pressure correction and the Jaumann update
// are evaluated: r* of Eq. 23.3, or r(t - dt) with -mcsph_predicted_geometry 0 (owned and ghost).
[[nodiscard]] const Vec2 *SplitStarPositions(Sim sim);
// -mcsph_density summation: rho_i = sum_j m_j W_ij (self included) of the owned particles on the positions x (owned
// and ghost), over the pair list (src/stages/density_summation.cpp).
PetscErrorCode            DensitySummation(Sim sim, const Vec2 *x, std::vector<PetscReal> &rho);
PetscErrorCode            StageContinuity(Sim sim, PetscReal dt); // Eq. 24: rho* = rho - rho div v** dt
// The velocity divergence of Eq. 7, div_i = sum_j V_j (v_j - v_i) . grad_i W_ij, over the pairs of `pairs` with the
// kernel gradients of `g` (which shares them), into divv[0, nx); shared by the continuity and density stages.
void           PairDivergence(const PairGeometry &pairs, const PairGeometry &g, const std::vector<PetscReal> &V,
                              const std::vector<Vec2> &v, PetscInt nx, std::vector<PetscReal> &divv);
// The split's div v (continuity, density) of owned and ghost velocities v on its second geometry (r*, or r(t - dt)
// with -mcsph_predicted_geometry 0), with the volumes V = m / rho of the current ghost densities; in axisymmetric
// geometry the meridian areas and div v plus the hoop rate v_r / r.
PetscErrorCode SplitDivergence(Sim sim, const std::vector<Vec2> &v, std::vector<PetscReal> &V,
                               std::vector<PetscReal> &divv);
PetscErrorCode StageEOS(Sim sim, PetscReal dt);                // Eqs. 30-32 (or the material's EOS): P = P(rho*, e)
PetscErrorCode StagePressureCorrection(Sim sim, PetscReal dt); // Eq. 25.1-25.2: v(t) = v** - (1/rho) grad P dt
// Axisymmetric geometry: the pressure part p_i s_i / (rho_i r_i) e_r of the hoop force on the split's second
// geometry, added to acc and kept for the energy stage (Scratch::step.hoop_p); MCSPH's and MCSPH-R's corrections.
PetscErrorCode SplitPressureHoopForce(Sim sim, std::vector<Vec2> &acc);
PetscErrorCode StagePositionUpdate(Sim sim, PetscReal dt); // Eq. 25.3: r(t) = r(t - dt) + dt/2 (v(t) + v(t - dt))
PetscErrorCode StageEnergy(Sim sim, PetscReal dt);         // Eqs. 19, 26 with Eq. 16: e += dt (1/rho) sigma : grad v
PetscErrorCode StageDensity(Sim sim, PetscReal dt);        // -mcsph_density_update motion: rho(t) from the motion
PetscErrorCode StageJaumann(Sim sim, PetscReal dt);        // Eqs. 27-29 (plane strain: S_zz with eps_zz = 0)
PetscErrorCode StagePlasticity(Sim sim, PetscReal dt);     // Eqs. 33-35 von Mises limit, with hardening
// At the start of a step (PipelineBeginStep): keeps eps_p(t) for the passes of the step (Scratch::plastic).
PetscErrorCode PlasticityBeginStep(Sim sim);
PetscErrorCode StageSmoothingLength(Sim sim, PetscReal dt); // -mcsph_smoothing_length density: h = hdx (m/rho)^(1/2)
PetscErrorCode StageCheckFinite(Sim sim, PetscReal t, PetscBool *ok);

// The conventional SPH baseline (-mcsph_scheme conventional, src/schemes/conventional/). The rate stages
// accumulate one right-hand side into sim->scratch.conv (acc, dedt, drho, L) on the pair geometry of the current pass
// (StageConvGeometry); StageConvUpdate takes the step tau of the pass (dt/2 for the predictor, dt for the corrector).
PetscErrorCode StageConvGeometry(Sim sim, PetscReal tau);        // kernel gradients on the pass's positions
PetscErrorCode StageConvDensitySum(Sim sim, PetscReal tau);      // -mcsph_density summation: rho = sum_j m_j W_ij
PetscErrorCode StageConvContinuity(Sim sim, PetscReal tau);      // Eq. 14 and the velocity gradient (Eqs. 7-8)
PetscErrorCode StageConvMomentum(Sim sim, PetscReal tau);        // Eqs. 15-16 with sigma = S - P I (Eq. 26)
PetscErrorCode StageArtificialViscosity(Sim sim, PetscReal tau); // Eqs. 20-21 into Eqs. 15-16
PetscErrorCode StageArtificialStress(Sim sim, PetscReal tau);    // Monaghan 2000 / Gray et al. 2001
PetscErrorCode StageXSPH(Sim sim, PetscReal tau);                // scratch.vpos: the velocity that moves x
PetscErrorCode StageBalsara(Sim sim, PetscReal tau);             // -mcsph_av_switch balsara: f_i (Balsara 1995)
PetscErrorCode StageMorrisMonaghan(Sim sim, PetscReal tau);      // -mcsph_av_switch morris_monaghan: alpha_i update
PetscErrorCode StageConvUpdate(Sim sim, PetscReal tau);          // q = q(t) + tau f, Jaumann Eq. 27
PetscErrorCode StageConvHold(Sim sim, PetscReal tau);            // held bodies: v = v_hold, x = x(t) + tau v_hold
// The contact SPH scheme (src/schemes/contact/stages.cpp).
PetscErrorCode StageContactSlopes(Sim sim, PetscReal tau); // standard velocity gradient, owned and ghost
PetscErrorCode StageContactRates(Sim sim, PetscReal tau);  // the pair contacts: L, drho, dv/dt, de/dt
// Shared with MCSPH-R: the reconstruction's slopes of v and sigma (S when with_S; x the positions of g, for
// -mcsph_contact_slope_gradient corrected) and the impedances rho c.
PetscErrorCode ContactSlopes(Sim sim, const PairGeometry &pairs, const PairGeometry &g, const std::vector<Vec2> &x,
                             const std::vector<Vec2> &v, bool with_S);
void           ContactImpedance(Sim sim, PetscInt nx);
// MCSPH-R (src/schemes/mcsph_r/stages.cpp): the split's continuity and pressure correction through the pair's
// Riemann problem on the pressure.
PetscErrorCode StageRiemannContinuity(Sim sim, PetscReal dt);         // Eq. 24 with the contact velocity U*
PetscErrorCode StageRiemannPressureCorrection(Sim sim, PetscReal dt); // Eqs. 25.1-25.2 with the contact pressure P*
} // namespace mcsph
