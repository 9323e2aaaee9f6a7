// Checks the pure pair terms of the conventional SPH baseline (include/mcsph/stages/conventional_terms.hpp):
// - Monaghan's artificial viscosity (Eqs. 20-21) acts only on approaching pairs, is symmetric in i and j, and has the
//   hand-computed value (-alpha c phi + beta phi^2)/rho, and its signal speed for the step limit;
// - the artificial stress tensor (Monaghan 2000, Gray et al. 2001) is -eps sigma/rho^2 along tensile principal axes
//   and zero along compressive ones, whatever the axes' orientation (a wrong rotation shows as a wrong tensor for
//   the rotated state), and vanishes under pure compression;
// - the artificial-stress weight is (W/W(dp))^n, 1 at the lattice spacing;
// - the XSPH weight is symmetric.
#include <cmath>
#include <petscsys.h>
#include "mcsph/stages/conventional_terms.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

static bool Close(double a, double b, double tol)
{
  return std::abs(a - b) <= tol * (std::abs(b) + 1e-300);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    const double h = 1e-4, c = 5000, rho = 2800, alpha = 1, beta = 1, eta = 0.1;
    const Vec2   x{0.8e-4, 0.3e-4}, vin{-100, -20}; // v_ij . x_ij < 0: approaching
    const double phi = pair::ViscosityPhi(vin, x, h, eta);
    const double pin = pair::ArtificialViscosity(phi, c, rho, alpha, beta);
    const double ref = h * Dot(vin, x) / (Norm2(x) + eta * eta * h * h);
    Verdict("artificial viscosity has the value of Eqs. 20-21",
            Close(phi, ref, 1e-12) && Close(pin, (-alpha * c * ref + beta * ref * ref) / rho, 1e-12) && pin > 0);
    Verdict("artificial viscosity is zero for receding pairs",
            pair::ViscosityPhi(-1.0 * vin, x, h, eta) == 0.0 &&
              pair::ArtificialViscosity(0.0, c, rho, alpha, beta) == 0.0);
    Verdict("artificial viscosity is symmetric in i and j", pair::ViscosityPhi(-1.0 * vin, -1.0 * x, h, eta) == phi);
    Verdict("viscous signal speed is 0.6 (alpha c + beta |phi|)",
            Close(pair::ViscositySignalSpeed(c, -phi, alpha, beta), 0.6 * (alpha * c - beta * phi), 1e-14));
  }
  {
    const double rho = 2000, eps = 0.3, s1 = 2e8, s2 = -1e8; // principal total stresses (tension positive)
    bool         ok = true;
    for (double th : {0.0, 0.3, PETSC_PI / 4, 1.2, 2.5}) {
      const double c = std::cos(th), s = std::sin(th);
      // sigma = Q diag(s1, s2) Q^T; with p = 0 the in-plane S equals sigma.
      const Stress S{c * c * s1 + s * s * s2, c * s * (s1 - s2), s * s * s1 + c * c * s2, 0};
      const Stress R  = pair::ArtificialStressTensor(S, 0.0, rho, eps);
      const double r1 = -eps * s1 / (rho * rho); // only the tensile axis gets a term
      ok = ok && Close(R.xx, c * c * r1, 1e-9) && Close(R.xy, c * s * r1, 1e-9) && Close(R.yy, s * s * r1, 1e-9);
    }
    Verdict("artificial stress acts along the tensile principal axis only, at any orientation", ok);
    const Stress C = pair::ArtificialStressTensor(Stress{1e7, 2e7, -3e7, 0}, 5e8, rho, eps); // strongly compressed
    Verdict("artificial stress vanishes under compression", C.xx == 0 && C.xy == 0 && C.yy == 0);
    Verdict("artificial-stress weight is 1 at the lattice spacing and (W/W(dp))^4",
            pair::ArtificialStressWeight(3.0, 3.0, 4.0) == 1.0 &&
              Close(pair::ArtificialStressWeight(3.0, 2.0, 4.0), std::pow(1.5, 4), 1e-14) &&
              Close(pair::ArtificialStressWeight(3.0, 2.0, 2.5), std::pow(1.5, 2.5), 1e-14));
  }
  Verdict("XSPH weight is symmetric for equal masses",
          pair::XSPHWeight(2.0, 1000, 3000, 0.5) == pair::XSPHWeight(2.0, 3000, 1000, 0.5));
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
