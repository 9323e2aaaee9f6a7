// Checks the cubic spline of paper Eq. 6 in 2D: it integrates to one (Eq. 3) on a lattice, its derivative matches a
// finite difference of W, F = (1/r) dW/dr is consistent with dW/dr, and the SPH gradient of a linear field is exact
// on a lattice up to the lattice error of the cubic spline (sum_j V_j (x_j - x_i) (grad_i W_ij)^T = I: 1.0105,
// 1.0067, 0.9991 for hdx 1.3, 1.5, 2.0). Guards against a wrong normalisation constant or a sign error in the kernel
// gradient, which would bias every stage. At a free surface: the plain gradient of a linear field falls short, the
// corrected one (-mcsph_gradient_correction linear) is exact, and the bending stiffness of a plate lattice that the
// account of the oscillating plate's period rests on (docs/validation/oscillating_plate.md).
#include <cmath>
#include <petscsys.h>
#include "mcsph/kernels/cubic_spline.hpp"
#include "mcsph/kernels/wendland_c2.hpp"
#include "mcsph/stages/pair_terms.hpp"

using namespace mcsph;

// A plate `rows` particles thick (y = (k - (rows - 1)/2) dx), infinite along x: the SPH velocity gradient
// sum_j V_j (v_j - v_i) (x) grad_i W_ij at a particle of row k for the field v(x), and B of the gradient correction.
template <class Field>
static void PlateGradient(int rows, int k, PetscReal hdx, Field v, Grad2 &L, Grad2 &B)
{
  const PetscReal dx = 1.0, h = hdx * dx, yi = k - 0.5 * (rows - 1);
  L = B = Grad2{0.0, 0.0, 0.0, 0.0};
  for (int r = 0; r < rows; r++)
    for (int ix = -6; ix <= 6; ix++) {
      const PetscReal x = ix * dx, y = r - 0.5 * (rows - 1);
      const PetscReal d = std::sqrt(x * x + (y - yi) * (y - yi));
      if (d == 0.0 || d >= 2.0 * h) continue;
      const Vec2 g = kernel::F(d, h) * Vec2{-x, yi - y}; // grad_i W_ij = F(r) (x_i - x_j), particle i at (0, yi)
      pair::AddGradient(L, dx * dx, v(x, y) - v(0.0, yi), g);
      pair::AddGradient(B, dx * dx, Vec2{x, y - yi}, g);
    }
}

static Grad2 Times(const Grad2 &L, const Grad2 &M)
{
  return {L.xx * M.xx + L.xy * M.yx, L.xx * M.xy + L.xy * M.yy, L.yx * M.xx + L.yy * M.yx, L.yx * M.xy + L.yy * M.yy};
}

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (PetscReal hdx : {1.3, 1.5, 2.0}) {
    const PetscReal dx = 1.0e-3, h = hdx * dx;
    PetscReal       sum = 0, gxx = 0, gxy = 0, gyy = 0;
    for (int i = -8; i <= 8; i++)
      for (int j = -8; j <= 8; j++) {
        const PetscReal x = i * dx, y = j * dx, r = std::sqrt(x * x + y * y);
        sum += dx * dx * kernel::W(r, h);
        // particle i at the origin, j at (x, y): grad_i W_ij = F(r) (x_i - x_j)
        const PetscReal F = kernel::F(r, h);
        gxx += dx * dx * x * (F * -x);
        gxy += dx * dx * x * (F * -y);
        gyy += dx * dx * y * (F * -y);
      }
    char msg[128];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "hdx %g lattice sum of W within 5e-3 of 1", (double)hdx));
    Verdict(msg, std::abs(sum - 1.0) < 5e-3);
    PetscCall(
      PetscSNPrintf(msg, sizeof(msg), "hdx %g lattice gradient of a linear field within 1.5e-2 of exact", (double)hdx));
    Verdict(msg, std::abs(gxx - 1.0) < 1.5e-2 && std::abs(gyy - 1.0) < 1.5e-2 && std::abs(gxy) < 1e-12);
  }
  {
    const PetscReal h      = 1.0;
    PetscReal       maxerr = 0, maxerrF = 0;
    for (PetscReal r = 0.05; r < 2.0; r += 0.0371) {
      const PetscReal e = 1e-6, fd = (kernel::W(r + e, h) - kernel::W(r - e, h)) / (2 * e);
      maxerr  = std::max(maxerr, std::abs(fd - kernel::dWdr(r, h)));
      maxerrF = std::max(maxerrF, std::abs(kernel::F(r, h) * r - kernel::dWdr(r, h)));
    }
    Verdict("dW/dr matches a central difference of W to 1e-7", maxerr < 1e-7);
    Verdict("F(r) r equals dW/dr", maxerrF < 1e-12);
    PetscReal maxerrI = 0;
    for (PetscReal r = 0.01; r < 2.0; r += 0.0137)
      maxerrI = std::max(maxerrI, std::abs(kernel::FInv(r, 1.0 / h) - kernel::F(r, h)));
    Verdict("FInv(r, 1/h) equals F(r, h)", maxerrI < 1e-12);
    PetscReal maxerrR = 0;
    for (PetscReal r = 0.01; r < 2.0; r += 0.0137)
      maxerrR = std::max(maxerrR, std::abs(kernel::FFromR2(r * r, 1.0 / h) - kernel::F(r, h)));
    Verdict("FFromR2(r^2, 1/h) equals F(r, h)", maxerrR < 1e-12);
    Verdict("compact support: W(2h) = dW/dr(2h) = 0", kernel::W(2.0, h) == 0.0 && kernel::dWdr(2.0, h) == 0.0);
    // Radial integral 2 pi int_0^2h W r dr = 1 by quadrature (Eq. 3, continuous).
    PetscReal I = 0;
    const int M = 20000;
    for (int k = 0; k < M; k++) {
      const PetscReal r = (k + 0.5) * 2.0 / M;
      I += 2 * PETSC_PI * r * kernel::W(r, h) * 2.0 / M;
    }
    Verdict("continuous normalisation within 1e-8", std::abs(I - 1.0) < 1e-8);
  }
  {
    // Wendland C2 (-mcsph_kernel wendland_c2): the same checks.
    const PetscReal h = 1.0;
    PetscReal       I = 0, maxerr = 0, maxerrF = 0;
    const int       M = 20000;
    for (int k = 0; k < M; k++) {
      const PetscReal r = (k + 0.5) * 2.0 / M;
      I += 2 * PETSC_PI * r * wendland::W(r, h) * 2.0 / M;
    }
    for (PetscReal r = 0.05; r < 2.0; r += 0.0371) {
      const PetscReal e = 1e-6, fd = (wendland::W(r + e, h) - wendland::W(r - e, h)) / (2 * e);
      maxerr  = std::max(maxerr, std::abs(fd - wendland::dWdr(r, h)));
      maxerrF = std::max(maxerrF, std::abs(wendland::FFromR2(r * r, 1.0 / h) * r - wendland::dWdr(r, h)));
    }
    Verdict("Wendland C2: continuous normalisation within 1e-8", std::abs(I - 1.0) < 1e-8);
    Verdict("Wendland C2: dW/dr matches a central difference of W to 1e-7", maxerr < 1e-7);
    Verdict("Wendland C2: FFromR2 r equals dW/dr", maxerrF < 1e-12);
    Verdict("Wendland C2: compact support", wendland::W(2.0, h) == 0.0 && wendland::dWdr(2.0, h) == 0.0);
    const PetscReal dx = 1.0e-3, hh = 2.0 * dx;
    PetscReal       sum = 0, gxx = 0;
    for (int i = -8; i <= 8; i++)
      for (int j = -8; j <= 8; j++) {
        const PetscReal x = i * dx, y = j * dx, r = std::sqrt(x * x + y * y);
        sum += dx * dx * wendland::W(r, hh);
        if (r > 0 && r < 2.0 * hh)
          gxx += dx * dx * x * (wendland::FFromR2(r * r, 1.0 / hh) * -x); // FFromR2 holds inside the support
      }
    Verdict("Wendland C2 hdx 2: lattice sum within 5e-3 of 1 and linear gradient within 1.5e-2",
            std::abs(sum - 1.0) < 5e-3 && std::abs(gxx - 1.0) < 1.5e-2);
  }
  {
    // -mcsph_gradient_correction linear at a free surface (the top row of a plate 10 particles thick, hdx 1.3): the
    // plain SPH gradient of a linear field misses by the cut-off support, L B^-1 (B^-T grad W) is exact.
    const Grad2 A{0.3, -0.7, 0.45, -0.2};
    auto        lin = [&](PetscReal x, PetscReal y) { return Vec2{A.xx * x + A.xy * y, A.yx * x + A.yy * y}; };
    Grad2       L, B;
    PlateGradient(10, 9, 1.3, lin, L, B);
    const Grad2 Lc = Times(L, pair::InverseOrIdentity(B, 0.1));
    Verdict("surface row: the plain gradient of a linear field is off by more than 10%",
            std::abs(L.yy / A.yy - 1.0) > 0.1 && std::abs(L.xy / A.xy - 1.0) > 0.1);
    Verdict("surface row: the corrected gradient of a linear field is exact to 1e-12",
            std::abs(Lc.xx - A.xx) < 1e-12 && std::abs(Lc.xy - A.xy) < 1e-12 && std::abs(Lc.yx - A.yx) < 1e-12 &&
              std::abs(Lc.yy - A.yy) < 1e-12);
    // The same through CorrectGradient, as the stages apply it pair by pair: sum V_j dv (x) (B^-T g) = L B^-1.
    const Grad2 Bi = pair::InverseOrIdentity(B, 0.1);
    const Vec2  g{0.37, -1.1}, gc = pair::CorrectGradient(Bi, g), dv{0.2, 0.9};
    Grad2       one{0, 0, 0, 0}, onec{0, 0, 0, 0};
    pair::AddGradient(one, 1.0, dv, g);
    pair::AddGradient(onec, 1.0, dv, gc);
    const Grad2 viaM = Times(one, Bi);
    Verdict("CorrectGradient(B^-1, g) gives dv (x) g times B^-1",
            std::abs(onec.xx - viaM.xx) < 1e-14 && std::abs(onec.xy - viaM.xy) < 1e-14 &&
              std::abs(onec.yx - viaM.yx) < 1e-14 && std::abs(onec.yy - viaM.yy) < 1e-14);
    const Grad2 I = pair::InverseOrIdentity(Grad2{0.2, 0.0, 0.0, 0.3}, 0.1);
    Verdict("InverseOrIdentity keeps the plain gradient where det B < det_min",
            I.xx == 1.0 && I.xy == 0.0 && I.yx == 0.0 && I.yy == 1.0);
    // The plate's bending stiffness (docs/validation/oscillating_plate.md): pure bending v_x = -x y (unit curvature
    // rate); each row's fibre strain rate s_k = L_xx at x = 0 against y_k. Stiffness ratio sum s_k^2 / sum y_k^2: about
    // 0.747 plain (a period 15.7% long) and 0.929 corrected (3.8% long) for 10 rows at hdx 1.3; 0.871 plain for 20.
    auto bend  = [](PetscReal x, PetscReal y) { return Vec2{-x * y, 0.5 * x * x}; };
    auto ratio = [&](int rows, bool corrected) {
      PetscReal num = 0, den = 0;
      for (int k = 0; k < rows; k++) {
        PlateGradient(rows, k, 1.3, bend, L, B);
        const Grad2     Lk = corrected ? Times(L, pair::InverseOrIdentity(B, 0.1)) : L;
        const PetscReal y  = k - 0.5 * (rows - 1);
        num += Lk.xx * Lk.xx;
        den += y * y;
      }
      return num / den;
    };
    const PetscReal bulk = [&] { // the lattice's own B_xx (1.0105 at hdx 1.3): the plain gradient's bulk error
      PlateGradient(41, 20, 1.3, lin, L, B);
      return B.xx;
    }();
    const PetscReal r10 = ratio(10, false) / (bulk * bulk), r10c = ratio(10, true),
                    r20 = ratio(20, false) / (bulk * bulk);
    Verdict("bending stiffness of 10 rows: plain 0.747 +- 0.005 (period +15.7%), corrected 0.929 +- 0.005 (+3.8%)",
            std::abs(r10 - 0.747) < 5e-3 && std::abs(r10c - 0.929) < 5e-3);
    Verdict("bending stiffness of 20 rows, plain: 0.871 +- 0.005 (period +7.1%)", std::abs(r20 - 0.871) < 5e-3);
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
