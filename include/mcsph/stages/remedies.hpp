#pragma once
// Remedies outside MCSPH, each off by default (README "Numerical stability").
// Artificial stress against the tensile instability (Monaghan 2000, J. Comput. Phys. 159:290; Gray, Monaghan &
// Swift 2001, Comput. Methods Appl. Mech. Engrg. 190:6641, section 4). Not part of MCSPH: off by default, selected
// with -mcsph_artificial_stress EPS. Each particle gets R_i, built in the principal frame of its in-plane Cauchy
// stress sigma = S - p I (paper Eq. 26): R'^{aa} = -eps sigma'^{aa} / rho^2 where sigma'^{aa} > 0 (tension), else 0,
// rotated back. A pair adds m_j f_ij^n (R_i + R_j) . grad_i W_ij to the acceleration of i (and minus m_i times
// the same to j), with f_ij = W(r_ij) / W(dx_ij): a short-range repulsion between particles in tension that grows
// as they approach closer than the initial spacing. Pure functions, no PETSc objects.
#include <cmath>
#include "mcsph/vec2.hpp"

namespace mcsph::pair {
// R_i of Gray et al. (2001), Eqs. 4.7-4.9 in 2D: the principal stresses of sigma = S - p I are
// m +- r with m = (sigma_xx + sigma_yy)/2, r = sqrt(((sigma_xx - sigma_yy)/2)^2 + sigma_xy^2), along the angle
// theta = atan2(2 sigma_xy, sigma_xx - sigma_yy)/2. R_zz is unused (plane strain has no z gradient).
[[nodiscard]] inline Stress ArtificialStress(const Stress &S, PetscReal p, PetscReal rho, PetscReal eps) noexcept
{
  const PetscReal sxx = S.xx - p, syy = S.yy - p, sxy = S.xy;
  const PetscReal m = 0.5 * (sxx + syy), d = 0.5 * (sxx - syy), r = std::sqrt(d * d + sxy * sxy);
  const PetscReal l1 = m + r, l2 = m - r, k = -eps / (rho * rho);
  const PetscReal R1 = l1 > 0.0 ? k * l1 : 0.0, R2 = l2 > 0.0 ? k * l2 : 0.0;
  if (R1 == 0.0 && R2 == 0.0) return {0.0, 0.0, 0.0, 0.0};
  const PetscReal th = 0.5 * std::atan2(2.0 * sxy, sxx - syy), c = std::cos(th), s = std::sin(th);
  // R = R1 e1 e1^T + R2 e2 e2^T with e1 = (c, s), e2 = (-s, c).
  return {R1 * c * c + R2 * s * s, (R1 - R2) * c * s, R1 * s * s + R2 * c * c, 0.0};
}

// f_ij^n = (W(r_ij) / W(dx_ij))^n of Monaghan (2000), Eq. 4.5, from the two kernel values.
[[nodiscard]] inline PetscReal ArtificialStressFactor(PetscReal W_r, PetscReal W_dx, PetscReal n) noexcept
{
  return W_dx > 0.0 ? std::pow(W_r / W_dx, n) : 0.0;
}
} // namespace mcsph::pair

namespace mcsph::pair {
// Artificial viscosity of Monaghan & Gingold (1983) in the form of Monaghan (1992), Ann. Rev. Astron. Astrophys.
// 30:543, Eq. 4.1 (not MCSPH, whose point is to do without it; the remedy for strong shocks, README "Numerical
// stability"): for an approaching pair (v_ij . x_ij < 0), mu_ij = h v_ij . x_ij / (|x_ij|^2 + 0.01 h^2) and
// Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij with pair means c_ij, rho_ij; zero for a receding pair.
[[nodiscard]] inline PetscReal ArtificialViscosity(Vec2 xij, Vec2 vij, PetscReal h, PetscReal c, PetscReal rho, PetscReal alpha, PetscReal beta) noexcept
{
  const PetscReal vr = Dot(vij, xij);
  if (vr >= 0.0) return 0.0;
  const PetscReal mu = h * vr / (Norm2(xij) + 0.01 * h * h);
  return (-alpha * c * mu + beta * mu * mu) / rho;
}
} // namespace mcsph::pair
