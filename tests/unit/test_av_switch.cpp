// Checks the pure formulas of the viscosity switches (include/mcsph/stages/conventional_terms.hpp):
// - div v and curl v from a velocity gradient L^{ab} = dv^a/dx^b: for the linear field v = (a x + b y, c x + d y)
//   they are a + d and c - b (a swapped xy/yx shows as the wrong sign of the curl);
// - Balsara's f (Balsara 1995) is 1 up to the 1e-4 c/h floor in pure compression or expansion, 0 in pure rotation,
//   0 and finite for a uniform velocity, 1/2 when |div v| = |curl v| (floor aside), and even in div v;
// - the Morris & Monaghan (1997) rate with the source of Rosswog et al. (2000): zero at alpha_min without compression,
//   the hand-computed decay -(alpha - alpha_min) l c/h, no source in expansion, the source
//   max(-div v, 0) (alpha_max - alpha) in compression; integrated by the scheme's midpoint rule at a constant div v it
//   reaches the fixed point (alpha_min l c/h + s alpha_max)/(l c/h + s), s = -div v, and never passes alpha_max.
#include <algorithm>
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
    const double a = 3.0, b = -1.5, c = 0.7, d = 2.0;
    const Grad2  L{a, b, c, d}; // xx = dvx/dx, xy = dvx/dy, yx = dvy/dx, yy = dvy/dy
    Verdict("div v and curl v of a linear field",
            pair::VelocityDivergence(L) == a + d && pair::VelocityCurl(L) == c - b);
  }
  {
    const double c = 5000, h = 1.5e-4, floor = 1e-4 * c / h; // floor 3.3e3 /s
    const double s = 1e7;                                    // a strain rate of an impact
    Verdict("Balsara f is 1 in pure compression and expansion (floor aside)",
            Close(pair::BalsaraFactor(-s, 0.0, c, h), s / (s + floor), 1e-14) &&
              pair::BalsaraFactor(-s, 0.0, c, h) > 0.999 &&
              pair::BalsaraFactor(s, 0.0, c, h) == pair::BalsaraFactor(-s, 0.0, c, h));
    Verdict("Balsara f is 0 in pure rotation", pair::BalsaraFactor(0.0, s, c, h) == 0.0);
    const double f0 = pair::BalsaraFactor(0.0, 0.0, c, h);
    Verdict("Balsara f is 0 and finite for a uniform velocity", f0 == 0.0 && std::isfinite(f0));
    Verdict("Balsara f is 1/2 when |div v| = |curl v| (floor aside)",
            Close(pair::BalsaraFactor(-s, -s, c, h), s / (2 * s + floor), 1e-14) &&
              std::abs(pair::BalsaraFactor(-s, s, c, h) - 0.5) < 1e-3);
  }
  {
    const double amin = 0.1, amax = 1.5, l = 0.2, c = 5000, h = 1.5e-4, k = l * c / h;
    Verdict("M&M rate is zero at alpha_min without compression",
            pair::MorrisMonaghanRate(amin, 0.0, c, h, amin, amax, l) == 0.0 &&
              pair::MorrisMonaghanRate(amin, 1e6, c, h, amin, amax, l) == 0.0);
    Verdict("M&M rate decays as -(alpha - alpha_min) l c/h",
            Close(pair::MorrisMonaghanRate(1.0, 0.0, c, h, amin, amax, l), -(1.0 - amin) * k, 1e-14));
    Verdict("M&M source is max(-div v, 0) (alpha_max - alpha) (none in expansion)",
            Close(pair::MorrisMonaghanRate(amin, -2e7, c, h, amin, amax, l), 2e7 * (amax - amin), 1e-14) &&
              pair::MorrisMonaghanRate(0.5, 2e7, c, h, amin, amax, l) ==
                pair::MorrisMonaghanRate(0.5, 0.0, c, h, amin, amax, l));
    // The scheme's midpoint predictor-corrector at a constant compression s, dt |div v| = 0.1.
    const double s = 2e7, dt = 0.1 / s, fixed = (amin * k + s * amax) / (k + s);
    double       alpha = amin, top = alpha;
    for (int n = 0; n < 400; n++) {
      const double half = alpha + 0.5 * dt * pair::MorrisMonaghanRate(alpha, -s, c, h, amin, amax, l);
      alpha             = alpha + dt * pair::MorrisMonaghanRate(half, -s, c, h, amin, amax, l);
      top               = std::max(top, alpha);
    }
    Verdict("M&M alpha reaches its fixed point in compression and never passes alpha_max",
            Close(alpha, fixed, 1e-10) && top <= amax);
    // Then the compression stops: alpha decays back towards alpha_min with the time h/(l c).
    for (int n = 0; n < 400; n++) {
      const double dtd  = 0.1 / k;
      const double half = alpha + 0.5 * dtd * pair::MorrisMonaghanRate(alpha, 0.0, c, h, amin, amax, l);
      alpha             = alpha + dtd * pair::MorrisMonaghanRate(half, 0.0, c, h, amin, amax, l);
    }
    Verdict("M&M alpha decays back to alpha_min", Close(alpha, amin, 1e-6) && alpha >= amin);
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
