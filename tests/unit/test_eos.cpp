// Checks the Mie-Grueneisen EOS (paper Eqs. 30-32), both Grueneisen forms, against hand-computed points: the
// coefficients a1..a3 of REFERENCE.md section 1, P on the Hugoniot at the 3.1 km/s state (31.87 GPa, REFERENCE.md
// section 3), a tension point, the energy term, and the sound speed (c = c0 at the reference state; c^2 against a
// finite difference).
// Guards against a wrong Eq. 32 (e.g. xi mixed up with Gamma) or a sign error in the compression branch.
// Also the energy an elastic scene without the energy equation stores (material.hpp): dw/drho = p/rho^2 for the
// barotropic linear EOS, zero for an EOS whose p needs e, and the shear part J2/(2 mu rho).
#include <cmath>
#include <petscsys.h>
#include "mcsph/eos.hpp"
#include "mcsph/material.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}
static bool Near(double a, double b, double rel)
{
  return std::abs(a - b) <= rel * std::abs(b);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  const eos::MieGruneisen m{2785.0, 5328.0, 1.338, 2.0};
  const auto              a = eos::Coefficients(m);
  Verdict("a1 = 79.06 GPa", Near(a.a1, 79.06e9, 5e-4));
  Verdict("a2 = 132.50 GPa", Near(a.a2, 132.50e9, 5e-4));
  Verdict("a3 = 80.54 GPa", Near(a.a3, 80.54e9, 5e-4));
  // Symmetric Al-Al impact at 3.1 km/s: up = 1550, Us = c0 + s up, rho = rho0 Us/(Us - up), e = up^2/2.
  const double up = 1550.0, Us = m.c0 + m.s * up, rho = m.rho0 * Us / (Us - up), e = 0.5 * up * up;
  // Eqs. 30-32 give 31.79 GPa here; REFERENCE.md quotes 31.87 (0.25% apart): hold 0.5%.
  Verdict("P at the 3.1 km/s Hugoniot state within 0.5% of 31.87 GPa",
          Near(eos::Pressure(m, a, rho, e), 31.87e9, 5e-3));
  // On its own Hugoniot the EOS returns P_H: P(rho, e_H) = P_H with e_H = P_H (1/rho0 - 1/rho)/2.
  {
    bool ok = true;
    for (auto form : {eos::GruneisenForm::PaperEq30, eos::GruneisenForm::GammaRhoConstant}) {
      eos::MieGruneisen mm = m;
      mm.form              = form;
      for (double et : {0.01, 0.1, 0.3}) {
        const double r = m.rho0 * (1 + et), ph = eos::HugoniotPressure(a, et), eh = 0.5 * ph * (1 / m.rho0 - 1 / r);
        ok = ok && Near(eos::Pressure(mm, a, r, eh), ph, 1e-12);
      }
    }
    Verdict("P(rho, e_H) = P_H on the Hugoniot (Eq. 30 identity)", ok);
  }
  // Hand-computed points of both Grueneisen forms: eta = 0.05, e = 0, P_H = a1 0.05 + a2 0.0025 + a3 0.000125.
  eos::MieGruneisen paper = m, grc = m;
  paper.form       = eos::GruneisenForm::PaperEq30;
  grc.form         = eos::GruneisenForm::GammaRhoConstant;
  const double eta = 0.05, ph = a.a1 * eta + a.a2 * eta * eta + a.a3 * eta * eta * eta;
  Verdict("paper Eq. 30: P(eta = 0.05, e = 0) = (1 - Gamma eta/2) P_H",
          Near(eos::Pressure(paper, a, m.rho0 * (1 + eta), 0.0), (1 - 0.5 * m.gamma * eta) * ph, 1e-12));
  Verdict("Gamma rho constant: P(eta = 0.05, e = 0) = (1 - Gamma eta/(2 (1 + eta))) P_H",
          Near(eos::Pressure(grc, a, m.rho0 * (1 + eta), 0.0), (1 - 0.5 * m.gamma * eta / (1 + eta)) * ph, 1e-12));
  Verdict("paper Eq. 30: P(eta = -0.01, e = 0) = (1 + Gamma 0.005) a1 (-0.01)",
          Near(eos::Pressure(paper, a, m.rho0 * 0.99, 0.0), (1 + 0.01) * a.a1 * -0.01, 1e-12));
  Verdict("paper Eq. 30: energy term Gamma rho e",
          Near(eos::Pressure(paper, a, 1.1 * m.rho0, 1.0e5) - eos::Pressure(paper, a, 1.1 * m.rho0, 0.0),
               m.gamma * 1.1 * m.rho0 * 1.0e5, 1e-12));
  Verdict("Gamma rho constant: energy term Gamma0 rho0 e",
          Near(eos::Pressure(grc, a, 1.1 * m.rho0, 1.0e5) - eos::Pressure(grc, a, 1.1 * m.rho0, 0.0),
               m.gamma * m.rho0 * 1.0e5, 1e-12));
  // Why the default is Gamma rho constant: a cold particle over-compressed to 2.5 rho0 (it happens in the jet of
  // high_velocity) has c^2 < 0 with the printed form (pressure falling with compression), c^2 > 0 with the other.
  Verdict("paper Eq. 30: c^2 < 0 at 2.5 rho0, e = 0", eos::SoundSpeed2(paper, a, 2.5 * m.rho0, 0.0) < 0.0);
  Verdict("Gamma rho constant: c^2 > 0 at 2.5 rho0, e = 0", eos::SoundSpeed2(grc, a, 2.5 * m.rho0, 0.0) > 0.0);
  Verdict("c = c0 at the reference state", Near(std::sqrt(eos::SoundSpeed2(m, a, m.rho0, 0.0)), m.c0, 1e-12));
  for (const eos::MieGruneisen &mm : {paper, grc}) {
    const double r = 3100.0, en = 4.0e5, d = 1e-3 * r, de = 1.0;
    const double dpdr = (eos::Pressure(mm, a, r + d, en) - eos::Pressure(mm, a, r - d, en)) / (2 * d);
    const double dpde = (eos::Pressure(mm, a, r, en + de) - eos::Pressure(mm, a, r, en - de)) / (2 * de);
    const double c2   = dpdr + eos::Pressure(mm, a, r, en) / (r * r) * dpde;
    Verdict("c^2 = dP/drho + P/rho^2 dP/de (finite difference, 1e-5)", Near(eos::SoundSpeed2(mm, a, r, en), c2, 1e-5));
  }
  {
    // The oscillating plate's gel (share/materials.dat): p = c0^2 (rho - rho0), w(rho) = int p/rho^2 drho.
    Material gel;
    gel.eos.type = eos::Type::Linear;
    gel.eos.mg   = {1000.0, 57.03, 0.0, 0.0};
    gel.strength = StrengthModel::Elastic;
    gel.mu       = 7.156e5;
    bool ok      = eos::BarotropicEnergy(gel.eos, 1000.0) == 0.0;
    for (double r : {990.0, 1000.5, 1030.0}) {
      const double d  = 1e-4 * r,
                   dw = (eos::BarotropicEnergy(gel.eos, r + d) - eos::BarotropicEnergy(gel.eos, r - d)) / (2 * d);
      ok = ok && Near(dw, eos::Pressure(gel.eos, r, 0.0) / (r * r), 1e-4) && eos::BarotropicEnergy(gel.eos, r) > 0.0;
    }
    Verdict("barotropic energy: w(rho0) = 0, w > 0 and dw/drho = p/rho^2 (finite difference, 1e-4)", ok);
    eos::Model mg_model;
    mg_model.mg = m;
    Verdict("barotropic energy is zero for an EOS that needs e (Mie-Grueneisen; e books the work)",
            eos::BarotropicEnergy(mg_model, 1.1 * m.rho0) == 0.0);
    const Stress S{2.0e4, 1.0e4, -3.0e4, 1.0e4}; // J2 = (4 + 9 + 1 + 2) e8 / 2 = 8e8
    Verdict("stored elastic energy: shear part J2 / (2 mu rho) plus the compression part",
            Near(StoredElasticEnergy(gel, 1010.0, S),
                 8.0e8 / (2.0 * gel.mu * 1010.0) + eos::BarotropicEnergy(gel.eos, 1010.0), 1e-14));
    gel.strength = StrengthModel::None;
    Verdict("stored elastic energy of a fluid: no shear part",
            StoredElasticEnergy(gel, 1010.0, S) == eos::BarotropicEnergy(gel.eos, 1010.0));
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
