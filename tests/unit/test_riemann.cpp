// Checks the pure pair terms of the contact SPH scheme (include/mcsph/stages/riemann_terms.hpp):
// - the acoustic Riemann solver returns the state itself for two equal states, is mirror-symmetric (swapping the
//   sides and reversing the axis gives the same contact), reproduces the exact acoustic solutions of a symmetric
//   impact (U* = 0, P* = P + Z u) and of a pressure jump between equal impedances (U* = -dP/2Z, P* the mean), and
//   satisfies both jump conditions across each wave (P* - P_L = Z_L (u_L - U*), P* - P_R = Z_R (U* - u_R));
// - minmod and the limited reconstruction: a linear velocity field reconstructs to the midpoint value on both sides
//   (no dissipation where the flow is smooth), a jump keeps its sign and never grows (no new extremum);
// - the contact velocity and traction keep the pair means across the axis and the Riemann values along it;
// - one pair's rates conserve momentum and total energy exactly (the pair's work on the two particles equals the
//   change of their kinetic energy), whatever the states.
// A sign error in the solver, a reconstruction that overshoots, or a work term booked with the wrong velocity fails
// one of these.
#include <cmath>
#include <petscsys.h>
#include "mcsph/stages/riemann_terms.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

static bool Close(double a, double b, double tol, double scale)
{
  return std::abs(a - b) <= tol * scale;
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    const pair::AxisState    s{120.0, 3e9, 1.5e7};
    const pair::ContactState c = pair::AcousticRiemann(s, s);
    Verdict("equal states are their own contact", Close(c.u, s.u, 1e-14, 120) && Close(c.P, s.P, 1e-14, 3e9));
  }
  {
    const pair::AxisState    L{300.0, 2e9, 1.4e7}, R{-50.0, 5e8, 2.1e7};
    const pair::ContactState a = pair::AcousticRiemann(L, R);
    const pair::ContactState b = pair::AcousticRiemann({-R.u, R.P, R.Z}, {-L.u, L.P, L.Z}); // mirrored
    Verdict("the solver is mirror-symmetric", Close(a.u, -b.u, 1e-13, 300) && Close(a.P, b.P, 1e-13, 1e10));
    Verdict("both jump conditions hold across the waves",
            Close(a.P - L.P, L.Z * (L.u - a.u), 1e-12, 1e10) && Close(a.P - R.P, R.Z * (a.u - R.u), 1e-12, 1e10));
  }
  {
    const double             Z = 1.5e7, u = 1550.0, P = 0.0;
    const pair::ContactState c = pair::AcousticRiemann({u, P, Z}, {-u, P, Z}); // symmetric impact
    Verdict("symmetric impact: U* = 0, P* = Z u", Close(c.u, 0.0, 1e-14, u) && Close(c.P, Z * u, 1e-14, Z * u));
    const pair::ContactState d = pair::AcousticRiemann({0.0, 2e9, Z}, {0.0, 1e9, Z}); // pressure jump at rest
    Verdict("pressure jump at rest: U* = dP/2Z toward the low side, P* the mean",
            Close(d.u, 1e9 / (2 * Z), 1e-14, 100) && Close(d.P, 1.5e9, 1e-14, 1e9));
    const pair::ContactState f = pair::AcousticRiemann({u, P, Z}, {u, P, Z});
    Verdict("no dissipation without a jump", f.P == P && f.u == u);
  }
  {
    Verdict("minmod",
            pair::Minmod(1.0, 2.0) == 1.0 && pair::Minmod(-3.0, -2.0) == -2.0 && pair::Minmod(1.0, -1.0) == 0.0 &&
              pair::Minmod(0.0, 5.0) == 0.0);
    // u(s) = 10 + 4 s along the axis; particles at s = 0 and s = r: both sides reconstruct to u(r/2).
    const double    r = 0.5;
    pair::AxisState L{10.0, 0, 1}, R{10.0 + 4.0 * r, 0, 1};
    pair::ReconstructAxisVelocity(L, R, 4.0, 4.0, r);
    Verdict("a linear field reconstructs to its midpoint value on both sides",
            Close(L.u, 11.0, 1e-14, 11) && Close(R.u, 11.0, 1e-14, 11));
    // A shock-like jump with steep one-sided slopes: the reconstructed jump keeps its sign and does not grow.
    bool ok = true;
    for (double sL : {-100.0, -1.0, 0.0, 3.0, 100.0})
      for (double sR : {-100.0, -1.0, 0.0, 3.0, 100.0}) {
        pair::AxisState A{5.0, 0, 1}, B{1.0, 0, 1};
        pair::ReconstructAxisVelocity(A, B, sL, sR, r);
        ok = ok && (A.u - B.u) >= 0.0 && (A.u - B.u) <= 4.0 + 1e-14 && A.u <= 5.0 && B.u >= 1.0;
      }
    Verdict("a jump keeps its sign, never grows, and makes no new extremum", ok);
  }
  {
    const Vec2               e{0.6, 0.8}, vbar{3.0, -1.0}, tbar{2e8, 5e7};
    const pair::ContactState c{7.0, 1e9};
    const Vec2               vs = pair::ContactVelocity(c, vbar, e), ts = pair::ContactTraction(c, tbar, e);
    const Vec2               tan{-0.8, 0.6};
    Verdict("contact velocity: U* along the axis, the mean across it",
            Close(Dot(vs, e), 7.0, 1e-14, 7) && Close(Dot(vs, tan), Dot(vbar, tan), 1e-14, 3));
    Verdict("contact traction: -P* along the axis, the mean across it",
            Close(Dot(ts, e), -1e9, 1e-14, 1e9) && Close(Dot(ts, tan), Dot(tbar, tan), 1e-14, 1e8));
  }
  {
    // One pair, the rates of riemann_terms.hpp: m_i a_i + m_j a_j = 0 and
    // m_i (de_i + v_i . a_i) + m_j (de_j + v_j . a_j) = 0.
    const double             mi = 2.0e-5, mj = 3.5e-5, rhoi = 2700, rhoj = 3100, gn = 4.0e6;
    const Vec2               e{0.28, -0.96}, vi{900.0, 40.0}, vj{-300.0, 10.0};
    const Vec2               ti{-2e9, 3e8}, tj{-1e9, -2e8};
    const pair::ContactState c = pair::AcousticRiemann({Dot(vi, e), -Dot(ti, e), 1.4e7},
                                                       {Dot(vj, e), -Dot(tj, e), 1.9e7});
    const Vec2   vs = pair::ContactVelocity(c, 0.5 * (vi + vj), e), ts = pair::ContactTraction(c, 0.5 * (ti + tj), e);
    const double coef = 2.0 * gn / (rhoi * rhoj);
    const Vec2   ai = (mj * coef) * ts, aj = -(mi * coef) * ts;
    const double dei = -mj * coef * pair::ContactWork(vi, vs, ts), dej = mi * coef * pair::ContactWork(vj, vs, ts);
    const Vec2   p     = mi * ai + mj * aj;
    const double dE    = mi * (dei + Dot(vi, ai)) + mj * (dej + Dot(vj, aj));
    const double scale = mi * std::abs(dei) + mi * std::abs(Dot(vi, ai));
    Verdict("a pair conserves momentum exactly", std::abs(p.x) + std::abs(p.y) <= 1e-15 * mi * std::sqrt(Norm2(ai)));
    Verdict("a pair conserves total energy exactly", std::abs(dE) <= 1e-14 * scale);
    Verdict("an approaching pair heats", dei + dej > 0.0);
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
