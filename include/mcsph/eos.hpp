#pragma once
// Equations of state as pure functions of one material's constants: Mie-Grueneisen (paper Eqs. 30-32), linear or
// stiffened (p = c0^2 (rho - rho0) + Gamma rho0 e) and ideal gas (p = (gamma - 1) rho e), chosen per material.
#include <cmath>
#include <petscsys.h>

namespace mcsph::eos {
// Form of the Grueneisen term. PaperEq30: P = (1 - Gamma eta/2) P_H + Gamma rho e with Gamma constant, as printed.
// GammaRhoConstant: Gamma rho = Gamma0 rho0 (the usual hydrocode assumption Gamma/V = const), which gives
// P = (1 - Gamma0 eta / (2 (1 + eta))) P_H + Gamma0 rho0 e. Both return P_H on the Hugoniot and agree to first
// order in eta; the printed form's factor (1 - Gamma eta/2) changes sign at eta = 2/Gamma (rho = 2 rho0 for
// aluminium), so an over-compressed particle there gets a pressure that falls with compression (c^2 < 0) and the
// run blows up; the Gamma rho = const form keeps c^2 > 0 at every compression.
enum class GruneisenForm {
  GammaRhoConstant = 0,
  PaperEq30        = 1
};

struct MieGruneisen {
  PetscReal     rho0, c0, s, gamma; // reference density, bulk sound speed, Us-up slope, Grueneisen constant
  GruneisenForm form = GruneisenForm::GammaRhoConstant;
};

struct HugoniotCoefficients {
  PetscReal a1, a2, a3;
};

// Eq. 32 with xi = s.
[[nodiscard]] inline HugoniotCoefficients Coefficients(const MieGruneisen &m) noexcept
{
  const PetscReal a1 = m.rho0 * m.c0 * m.c0, sm1 = m.s - 1.0;
  return {a1, a1 * (1.0 + 2.0 * sm1), a1 * (2.0 * sm1 + 3.0 * sm1 * sm1)};
}

// P_H(eta) of Eq. 31 and its derivative dP_H/deta.
[[nodiscard]] inline PetscReal HugoniotPressure(const HugoniotCoefficients &a, PetscReal eta) noexcept
{
  return eta > 0.0 ? eta * (a.a1 + eta * (a.a2 + eta * a.a3)) : a.a1 * eta;
}
[[nodiscard]] inline PetscReal HugoniotSlope(const HugoniotCoefficients &a, PetscReal eta) noexcept
{
  return eta > 0.0 ? a.a1 + eta * (2.0 * a.a2 + 3.0 * eta * a.a3) : a.a1;
}

// Factor of P_H in Eq. 30 and its derivative with respect to eta, for either form.
[[nodiscard]] inline PetscReal HugoniotFactor(const MieGruneisen &m, PetscReal eta) noexcept
{
  return m.form == GruneisenForm::PaperEq30 ? 1.0 - 0.5 * m.gamma * eta : 1.0 - 0.5 * m.gamma * eta / (1.0 + eta);
}
[[nodiscard]] inline PetscReal HugoniotFactorSlope(const MieGruneisen &m, PetscReal eta) noexcept
{
  return m.form == GruneisenForm::PaperEq30 ? -0.5 * m.gamma : -0.5 * m.gamma / ((1.0 + eta) * (1.0 + eta));
}
// Gamma rho: the coefficient of e.
[[nodiscard]] inline PetscReal GammaRho(const MieGruneisen &m, PetscReal rho) noexcept
{
  return m.form == GruneisenForm::PaperEq30 ? m.gamma * rho : m.gamma * m.rho0;
}

// P(rho, e), Eq. 30 with eta = rho/rho0 - 1.
[[nodiscard]] inline PetscReal Pressure(const MieGruneisen &m, const HugoniotCoefficients &a, PetscReal rho,
                                        PetscReal e) noexcept
{
  const PetscReal eta = rho / m.rho0 - 1.0;
  return HugoniotFactor(m, eta) * HugoniotPressure(a, eta) + GammaRho(m, rho) * e;
}

// Squared adiabatic sound speed of Eq. 30: c^2 = dP/drho|_e + (P/rho^2) dP/de|_rho.
[[nodiscard]] inline PetscReal SoundSpeed2(const MieGruneisen &m, const HugoniotCoefficients &a, PetscReal rho,
                                           PetscReal e) noexcept
{
  const PetscReal eta    = rho / m.rho0 - 1.0;
  const PetscReal ph     = HugoniotPressure(a, eta);
  const PetscReal dgr    = m.form == GruneisenForm::PaperEq30 ? m.gamma : 0.0; // d(Gamma rho)/drho
  const PetscReal dpdrho = (HugoniotFactor(m, eta) * HugoniotSlope(a, eta) + HugoniotFactorSlope(m, eta) * ph) /
      m.rho0 +
    dgr * e;
  const PetscReal p = Pressure(m, a, rho, e);
  return dpdrho + p * GammaRho(m, rho) / (rho * rho);
}

// The EOS of one material. Every type is affine in e at fixed rho: p = f(rho) + g(rho) e.
enum class Type {
  MieGruneisen = 0, // paper Eqs. 30-32 with mg and a
  Linear       = 1, // p = c0^2 (rho - rho0) + Gamma rho0 e (Gamma = 0: the weakly compressible solid of Gray et al.)
  IdealGas     = 2  // p = (gas_gamma - 1) rho e
};

struct Model {
  Type                 type = Type::MieGruneisen;
  MieGruneisen         mg{0.0, 0.0, 0.0, 0.0}; // rho0, c0, s, Gamma (Linear reads rho0, c0, Gamma)
  HugoniotCoefficients a{0.0, 0.0, 0.0};       // Eq. 32, from mg
  PetscReal            gas_gamma = 1.4;        // ratio of specific heats (IdealGas)
};

[[nodiscard]] inline PetscReal Pressure(const Model &m, PetscReal rho, PetscReal e) noexcept
{
  switch (m.type) {
  case Type::Linear: return m.mg.c0 * m.mg.c0 * (rho - m.mg.rho0) + m.mg.gamma * m.mg.rho0 * e;
  case Type::IdealGas: return (m.gas_gamma - 1.0) * rho * e;
  default: return Pressure(m.mg, m.a, rho, e);
  }
}

// Squared adiabatic sound speed c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho.
[[nodiscard]] inline PetscReal SoundSpeed2(const Model &m, PetscReal rho, PetscReal e) noexcept
{
  switch (m.type) {
  case Type::Linear: return m.mg.c0 * m.mg.c0 + Pressure(m, rho, e) * m.mg.gamma * m.mg.rho0 / (rho * rho);
  case Type::IdealGas: return m.gas_gamma * (m.gas_gamma - 1.0) * e;
  default: return SoundSpeed2(m.mg, m.a, rho, e);
  }
}

// A floor for the step's sound speed: the reference sound speed of the solids' EOS, zero for a gas (whose sound speed
// is then set by its state alone).
[[nodiscard]] inline PetscReal ReferenceSoundSpeed2(const Model &m) noexcept
{
  return m.type == Type::IdealGas ? 0.0 : m.mg.c0 * m.mg.c0;
}

// Specific internal energy stored by compression in a barotropic EOS (one whose p does not depend on e: linear with
// Gamma = 0), w(rho) = int_rho0^rho p/rho'^2 drho' = c0^2 (ln(rho/rho0) + rho0/rho - 1), exact for p = c0^2 (rho -
// rho0). Without the energy equation e is not evolved, and this is the volumetric part of the internal energy the
// energy books count. Zero for the other types (their p needs e, so e is a field and books the work itself).
[[nodiscard]] inline PetscReal BarotropicEnergy(const Model &m, PetscReal rho) noexcept
{
  if (m.type != Type::Linear || m.mg.gamma != 0.0) return 0.0;
  return m.mg.c0 * m.mg.c0 * (std::log(rho / m.mg.rho0) + m.mg.rho0 / rho - 1.0);
}

// Whether p depends on e (then the energy equation, Eq. 19, is part of the scene's physics).
[[nodiscard]] inline bool DependsOnEnergy(const Model &m) noexcept
{
  switch (m.type) {
  case Type::IdealGas: return true;
  default: return m.mg.gamma != 0.0;
  }
}
} // namespace mcsph::eos
