#pragma once
// Pure pair physics of the contact SPH scheme (-mcsph_scheme contact, src/schemes/contact/): Parshikov & Medin,
// J. Comput. Phys. 180 (2002) 358, "Smoothed particle hydrodynamics using interparticle contact algorithms". Each
// pair interacts through a contact at its midpoint whose normal velocity and normal stress solve a Riemann problem on
// the pair axis; no artificial viscosity. No PETSc objects, no allocation.
//
// Notation: e = (x_j - x_i)/|x_j - x_i| points from i to j (it is grad_i W_ij / |grad_i W_ij|: the kernel falls
// off with distance). On that axis a particle's state is its normal velocity u = v . e and its normal "pressure"
// P = -e . sigma . e (sigma = S - p I, tension positive; P > 0 in compression), i on the left, j on the right.
#include <cmath>
#include "mcsph/vec2.hpp"

namespace mcsph::pair {
struct AxisState {
  PetscReal u; // normal velocity v . e
  PetscReal P; // normal pressure -e . sigma . e
  PetscReal Z; // acoustic impedance rho c
};

struct ContactState {
  PetscReal u; // the contact's normal velocity U*
  PetscReal P; // the contact's normal pressure P*
};

// The acoustic (linearised) Riemann solver: the two-shock solution for waves of impedance Z_L and Z_R,
//   U* = (Z_L u_L + Z_R u_R - (P_R - P_L)) / (Z_L + Z_R),
//   P* = (Z_R P_L + Z_L P_R + Z_L Z_R (u_L - u_R)) / (Z_L + Z_R)
// (Parshikov & Medin 2002, the acoustic approximation of their contact problem; Toro 2009 section 9.3 for the
// derivation). An approaching pair (u_L > u_R) raises P* above the impedance-weighted mean: the scheme's only
// dissipation, upwind, made by the Riemann problem itself.
[[nodiscard]] inline ContactState AcousticRiemann(const AxisState &L, const AxisState &R) noexcept
{
  const PetscReal zs = L.Z + R.Z;
  return {(L.Z * L.u + R.Z * R.u - (R.P - L.P)) / zs, (R.Z * L.P + L.Z * R.P + L.Z * R.Z * (L.u - R.u)) / zs};
}

// minmod(a, b): the smaller slope when both have one sign, else 0 (van Leer 1979; Toro 2009 section 13.8).
[[nodiscard]] inline PetscReal Minmod(PetscReal a, PetscReal b) noexcept
{
  if (a * b <= 0.0) return 0.0;
  return std::fabs(a) < std::fabs(b) ? a : b;
}

// The directional derivative e . (L e) of the normal velocity along e, from a velocity gradient L^{ab} = dv^a/dx^b.
[[nodiscard]] inline PetscReal AxisSlope(const Grad2 &L, Vec2 e) noexcept
{
  return e.x * (L.xx * e.x + L.xy * e.y) + e.y * (L.yx * e.x + L.yy * e.y);
}

// The gradient of the in-plane total stress sigma = S - p I of one particle: grad sigma_xx, grad sigma_xy,
// grad sigma_yy.
struct StressGradient {
  Vec2 xx, xy, yy;
};

// The directional derivative of the normal pressure P = -e . sigma . e along e.
[[nodiscard]] inline PetscReal AxisPressureSlope(const StressGradient &g, Vec2 e) noexcept
{
  return -(e.x * e.x * Dot(g.xx, e) + 2.0 * e.x * e.y * Dot(g.xy, e) + e.y * e.y * Dot(g.yy, e));
}

// One MUSCL step on the pair: a, b the values at i (s = 0) and j (s = r), sa, sb their slopes along e; each
// extrapolated to the contact at s = r/2 with its slope limited against the central difference (b - a)/r (minmod).
inline void Reconstruct(PetscReal &a, PetscReal &b, PetscReal sa, PetscReal sb, PetscReal r) noexcept
{
  const PetscReal sc = (b - a) / r;
  const PetscReal ac = a + 0.5 * r * Minmod(sa, sc), bc = b - 0.5 * r * Minmod(sb, sc);
  a = ac;
  b = bc;
}

// The normal velocities of i and j extrapolated to the contact at the pair midpoint (r/2 from each), each with its
// own slope limited against the pair's central difference (u_R - u_L)/r (MUSCL with minmod). For a linear velocity
// field both equal the midpoint value, and the Riemann dissipation vanishes: second order where the flow is smooth,
// first order (the plain states) at a shock.
inline void ReconstructAxisVelocity(AxisState &L, AxisState &R, PetscReal sL, PetscReal sR, PetscReal r) noexcept
{
  Reconstruct(L.u, R.u, sL, sR, r);
}

// The contact's full velocity and traction: the Riemann solution along e, the pair means across it (the tangential
// problem is not solved: Parshikov & Medin 2002 take the tangential stress from the particles' mean).
// vbar = (v_i + v_j)/2, tbar = (sigma_i + sigma_j) . e / 2.
[[nodiscard]] inline Vec2 ContactVelocity(const ContactState &c, Vec2 vbar, Vec2 e) noexcept
{
  return vbar + (c.u - Dot(vbar, e)) * e;
}
[[nodiscard]] inline Vec2 ContactTraction(const ContactState &c, Vec2 tbar, Vec2 e) noexcept
{
  return tbar + (-c.P - Dot(tbar, e)) * e;
}

// The pair's rates (Parshikov & Medin 2002, their continuity, momentum and energy equations with the contact values
// in place of the pair means), for G = grad_i W_ij, |G| = g, t* the contact traction and v* its velocity:
//   dv_i/dt   +=  2 m_j / (rho_i rho_j) g t*                       (j: -2 m_i / (rho_i rho_j) g t*),
//   de_i/dt   += -2 m_j / (rho_i rho_j) g (v_i - v*) . t*           (j: +2 m_i / (rho_i rho_j) g (v_j - v*) . t*),
//   L_i       +=  2 (m_j / rho_j) (v* - v_i) (x) G                 (j: 2 (m_i / rho_i) (v_j - v*) (x) G),
// and drho_i/dt = -rho_i tr L_i. The forces are antisymmetric (momentum exact) and the pair's work on the two
// particles equals the change of their kinetic energy (total energy exact). With v* = (v_i + v_j)/2 and
// t* = tbar this is the standard SPH sum.
[[nodiscard]] inline PetscReal ContactWork(Vec2 v, Vec2 vstar, Vec2 tstar) noexcept
{
  return Dot(v - vstar, tstar);
}
} // namespace mcsph::pair
