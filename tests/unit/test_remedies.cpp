// Checks the pair functions of the optional remedies outside MCSPH (include/mcsph/stages/conventional_terms.hpp, shared
// with the conventional scheme).
// The artificial stress of Gray, Monaghan & Swift (2001) / Monaghan (2000), against the tensile instability:
// - a state in compression (both principal stresses negative) gets no artificial stress, so the term cannot touch
//   the shocked material MCSPH is validated on;
// - uniaxial tension sigma_xx = T gets R_xx = -eps T / rho^2 and nothing else;
// - the principal-frame construction is objective: a rotated tension gives the rotated R (R' = Q R Q^T);
// - mixed principal stresses keep only the tensile one;
// - two particles in tension closer than the spacing repel (the pair acceleration of i points away from j), more
//   strongly the closer they are (f^n grows), and the pair force is antisymmetric.
// The artificial viscosity of Monaghan (1992), Eq. 4.1, against shock interpenetration:
// - a receding pair gets none (no force where the flow expands), an approaching pair a positive Pi that grows with
//   the closing speed (linear term alpha c mu, quadratic beta mu^2);
// - its heating m_j Pi_ij v_ij . grad_i W_ij / 2 is non-negative for an approaching pair (viscosity only dissipates);
// - its force slows the approach: the acceleration of i points away from j.
// Guards against a sign error (which would pull particles together, or heat by accelerating) or a wrong rotation.
#include <cmath>
#include <petscsys.h>
#include "mcsph/kernels/cubic_spline.hpp"
#include "mcsph/stages/conventional_terms.hpp"
#include "mcsph/stages/pair_terms.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

static bool Near(PetscReal a, PetscReal b, PetscReal scale)
{
  return std::abs(a - b) <= 1e-12 * scale;
}

int main(int argc, char **argv)
{
  const PetscReal eps = 0.3, rho = 2785.0, T = 1.0e9, k = eps * T / (rho * rho);
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    const Stress R = pair::ArtificialStressTensor({1.0e8, 5.0e7, -2.0e8, 1.0e8}, 2.0e9, rho, eps);
    Verdict("compression gives no artificial stress", R.xx == 0.0 && R.xy == 0.0 && R.yy == 0.0);
  }
  {
    // sigma = S - p I with S = (2T/3, 0, -T/3), p = -T/3: sigma_xx = T, sigma_yy = 0.
    const Stress R = pair::ArtificialStressTensor({2.0 * T / 3.0, 0.0, -T / 3.0, -T / 3.0}, -T / 3.0, rho, eps);
    Verdict("uniaxial tension: R_xx = -eps T / rho^2, R_xy = R_yy = 0",
            Near(R.xx, -k, k) && Near(R.xy, 0.0, k) && Near(R.yy, 0.0, k));
  }
  {
    // The same tension along the direction at 30 degrees: sigma = T n n^T, n = (c, s); expect R = -k n n^T.
    const PetscReal c = std::cos(PETSC_PI / 6), s = std::sin(PETSC_PI / 6);
    const Stress    R = pair::ArtificialStressTensor({T * c * c, T * c * s, T * s * s, 0.0}, 0.0, rho, eps);
    Verdict("rotated tension gives the rotated R",
            Near(R.xx, -k * c * c, k) && Near(R.xy, -k * c * s, k) && Near(R.yy, -k * s * s, k));
  }
  {
    // Principal stresses +T along x and -2T along y: only the tensile one counts.
    const Stress R = pair::ArtificialStressTensor({T, 0.0, -2.0 * T, 0.0}, 0.0, rho, eps);
    Verdict("mixed state keeps only the tensile principal stress",
            Near(R.xx, -k, k) && Near(R.yy, 0.0, k) && Near(R.xy, 0.0, k));
  }
  {
    // Two particles on the x axis in uniaxial x tension, i at the origin, j at +r: the pair acceleration of i,
    // m_j f^n (R_i + R_j) . grad_i W_ij, must point in -x (away from j) and grow as r shrinks below dx.
    const PetscReal dx = 1.0e-4, h = 1.3 * dx, m = rho * dx * dx, n = 4.0;
    const Stress    R = pair::ArtificialStressTensor({T, 0.0, 0.0, 0.0}, 0.0, rho, eps);
    PetscReal       a[2];
    const PetscReal rs[2] = {0.9 * dx, 0.6 * dx};
    for (int q = 0; q < 2; q++) {
      const PetscReal r = rs[q];
      const Vec2      gradW{kernel::F(r, h) * -r, 0.0}; // grad_i W_ij = F(r) (x_i - x_j)
      const PetscReal f  = pair::ArtificialStressWeight(kernel::W(r, h), kernel::W(dx, h), n);
      const Vec2      ai = m * f * pair::StressBracket(R, R, gradW);
      a[q]               = ai.x;
    }
    Verdict("particles in tension closer than dx repel", a[0] < 0.0 && a[1] < 0.0);
    Verdict("the repulsion grows as they approach", a[1] < a[0]);
    Verdict("f^n is 1 at the initial spacing",
            Near(pair::ArtificialStressWeight(kernel::W(dx, h), kernel::W(dx, h), n), 1.0, 1.0));
  }
  {
    // i at the origin, j at +r along x; v_ij = v_i - v_j, x_ij = x_i - x_j = (-r, 0).
    const PetscReal dx = 1.0e-4, h = 1.3 * dx, r = dx, c = 5000.0, m = rho * dx * dx;
    const Vec2      xij{-r, 0.0}, gradW{kernel::F(r, h) * -r, 0.0};
    const PetscReal recede = pair::ArtificialViscosity(pair::ViscosityPhi({-100.0, 0.0}, xij, h, 0.1), c, rho, 1.0,
                                                       2.0);
    const PetscReal slow   = pair::ArtificialViscosity(pair::ViscosityPhi({100.0, 0.0}, xij, h, 0.1), c, rho, 1.0, 2.0),
                    fast = pair::ArtificialViscosity(pair::ViscosityPhi({1000.0, 0.0}, xij, h, 0.1), c, rho, 1.0, 2.0);
    Verdict("artificial viscosity: none for a receding pair", recede == 0.0);
    Verdict("artificial viscosity: positive for an approaching pair, growing with the closing speed",
            slow > 0.0 && fast > slow);
    const PetscReal mu = h * -100.0 * r / (r * r + 0.01 * h * h);
    Verdict("artificial viscosity: Pi = (-alpha c mu + beta mu^2) / rho",
            Near(slow, (-c * mu + 2.0 * mu * mu) / rho, slow));
    const Vec2      vij{100.0, 0.0};
    const PetscReal heat = 0.5 * m * slow * Dot(vij, gradW);
    const Vec2      ai   = -(m * slow) * gradW;
    Verdict("artificial viscosity: heating is non-negative", heat > 0.0);
    Verdict("artificial viscosity: slows the approach (a_i points away from j)", ai.x < 0.0);
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
