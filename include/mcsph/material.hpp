#pragma once
// Materials: the constants of one material read from the data file in share/ (docs/method.md, "Materials"),
// overridable per body by options: an equation of state (eos.hpp) and a strength model.
#include <string>
#include <vector>
#include <petscsys.h>
#include "mcsph/eos.hpp"
#include "mcsph/strength.hpp"

namespace mcsph {
// Strength model: None is a fluid (no deviatoric stress), Elastic a hypoelastic solid (Eqs. 27-29) and
// ElasticPlastic adds the von Mises limit (Eqs. 33-35).
enum class StrengthModel {
  None           = 0,
  Elastic        = 1,
  ElasticPlastic = 2
};
// The registered names (registry.hpp) of an EOS type and a strength model, "?" for one no registered setter gives.
const char *EOSTypeName(eos::Type type);
const char *StrengthModelName(StrengthModel model);
// The same indexed by enum value, EOSTypeNames[(int)type], for the code that still indexes the former name arrays.
struct EOSTypeNameTable {
  const char *operator[](int type) const { return EOSTypeName((eos::Type)type); }
};
struct StrengthModelNameTable {
  const char *operator[](int model) const { return StrengthModelName((StrengthModel)model); }
};
inline constexpr EOSTypeNameTable       EOSTypeNames{};
inline constexpr StrengthModelNameTable StrengthModelNames{};

struct Material {
  std::string   name;
  eos::Model    eos; // type and constants; eos.mg.rho0 is the reference density of every type
  StrengthModel strength = StrengthModel::None;
  PetscReal     mu       = 0.0; // shear modulus (Eq. 27)
  PetscReal     Y0       = 0.0; // yield stress (Eq. 34)

  [[nodiscard]] PetscReal rho0() const noexcept { return eos.mg.rho0; }
  [[nodiscard]] bool      HasStrength() const noexcept { return strength != StrengthModel::None; }
  [[nodiscard]] bool      HasPlasticity() const noexcept { return strength == StrengthModel::ElasticPlastic; }
};

// Specific internal energy of a particle when the energy equation is off (e is then not a field): the energy
// stored by compression in the barotropic EOS (eos::BarotropicEnergy) plus the elastic shear energy J2 / (2 mu rho)
// of its deviatoric stress (Eq. 35's J2, S_zz included). Both are exact for small strains of a linear elastic solid
// and turn the books' total (kinetic + internal) into the conserved one for an elastic scene without Eq. 19.
[[nodiscard]] inline PetscReal StoredElasticEnergy(const Material &m, PetscReal rho, const Stress &S) noexcept
{
  const PetscReal shear = m.HasStrength() && m.mu > 0.0 ? strength::J2(S) / (2.0 * m.mu * rho) : 0.0;
  return eos::BarotropicEnergy(m.eos, rho) + shear;
}

// Reads every material of the table: one material a line, `name key=value ...` ('#' comments); keys eos, rho0, c0, s,
// Gamma, gas_gamma, strength, mu, Y0 (share/materials.dat documents them). Each material is validated.
PetscErrorCode MaterialTableLoad(MPI_Comm comm, const char path[], std::vector<Material> &table);
// Finds a material by name; an unknown name is an error listing the valid names.
PetscErrorCode MaterialTableFind(const std::vector<Material> &table, const char name[], Material &m);
// Reads -<prefix>eos, rho0, c0, s, gamma, gas_gamma, strength, mu, Y0 overrides and validates the result. The EOS
// and strength model are names of their registries (registry.hpp).
PetscErrorCode MaterialSetFromOptions(PetscOptionItems *PetscOptionsObject, const char prefix[], Material &m);
// Checks the constants the material's EOS and strength model need (positive density, sound speed ...) and derives
// the Mie-Grueneisen coefficients. where starts every message: an option prefix (-mcsph_target_) or
// "file:line (name): ".
PetscErrorCode MaterialFinish(const char where[], Material &m);
} // namespace mcsph
