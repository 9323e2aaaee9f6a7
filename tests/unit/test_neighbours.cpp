// Checks that the binned pair finder (cell list on the cell DM's grid) and the O(N^2) reference finder give the same
// pair set, for a disordered cloud with two smoothing lengths (the symmetric average h_ij) in an open and in a
// y-periodic domain (minimum image), and that a list built with a skin stays complete while particles move less
// than half the skin (with h growing, its move plus its h growth), that a search spanning two cells each side finds
// every pair when h outgrew the cells, that a small body in a wide domain is binned over its own cells only, and that
// PairListOrder gives the order of a full sort by particle ids. Guards against missed pairs at cell and periodic
// boundaries, against a build that costs the domain instead of the particles, and against an order that would make
// N ranks differ from one.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <petscsys.h>
#include "mcsph/neighbours.hpp"
#include "mcsph/kernels/cubic_spline.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

static std::set<std::pair<PetscInt, PetscInt>> Active(const Domain &dom, const PairList &pl, const std::vector<Vec2> &x,
                                                      const std::vector<PetscReal> &h)
{
  std::set<std::pair<PetscInt, PetscInt>> s;
  for (size_t k = 0; k < pl.i.size(); k++) {
    const PetscInt  i = pl.i[k], j = pl.j[k];
    const PetscReal rc = kernel::kSupport * 0.5 * (h[i] + h[j]);
    if (Norm2(dom.Separation(x[i], x[j])) < rc * rc) s.insert({std::min(i, j), std::max(i, j)});
  }
  return s;
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  std::mt19937                           gen(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int periodic = 0; periodic < 2; periodic++) {
    const PetscInt         n  = 1500;
    const PetscReal        dx = 1.0, hmax = 2.6 * dx, skin = 0.4 * hmax;
    Domain                 dom;
    std::vector<Vec2>      x(n);
    std::vector<PetscReal> h(n);
    dom.lo[0] = dom.lo[1] = 0.0;
    dom.hi[0]             = 40.0;
    dom.hi[1]             = 30.0;
    dom.periodic[1]       = periodic ? PETSC_TRUE : PETSC_FALSE;
    for (int d = 0; d < 2; d++) {
      dom.ncell[d] = (PetscInt)std::floor(dom.Length(d) / (kernel::kSupport * hmax + skin));
      dom.cell[d]  = dom.Length(d) / dom.ncell[d];
    }
    for (PetscInt p = 0; p < n; p++) {
      x[p] = {dom.lo[0] + U(gen) * dom.Length(0), dom.lo[1] + U(gen) * dom.Length(1) * 0.999999};
      h[p] = U(gen) < 0.5 ? 1.3 * dx : hmax;
    }
    CellList cl;
    PairList binned, brute;
    PetscCall(CellListBuild(dom, n, x.data(), cl));
    PetscCall(PairListBuild(dom, cl, n, x.data(), h.data(), skin, binned));
    PetscCall(PairListBuildBruteForce(dom, n, x.data(), h.data(), skin, brute));
    std::set<std::pair<PetscInt, PetscInt>> a(binned.i.size() ? std::set<std::pair<PetscInt, PetscInt>>()
                                                              : std::set<std::pair<PetscInt, PetscInt>>());
    for (size_t k = 0; k < binned.i.size(); k++) a.insert({binned.i[k], binned.j[k]});
    std::set<std::pair<PetscInt, PetscInt>> b;
    for (size_t k = 0; k < brute.i.size(); k++) b.insert({brute.i[k], brute.j[k]});
    Verdict(periodic ? "periodic: binned and brute-force pair sets identical"
                     : "open: binned and brute-force pair sets identical",
            a == b && a.size() == binned.i.size() && !a.empty());
    PetscCall(
      PetscPrintf(PETSC_COMM_WORLD, "pairs counted once each: %s\n", a.size() == binned.i.size() ? "yes" : "no"));
    // PairListOrder: with shuffled ids and the last 300 points as ghosts, the order must be the one a full sort by
    // (smaller id, larger id) gives, with the pairs of two ghosts dropped (the order N ranks reproduce).
    {
      const PetscInt          nowned = n - 300;
      std::vector<PetscInt64> pid(n);
      for (PetscInt p = 0; p < n; p++) pid[p] = 1000 + 3 * p;
      std::shuffle(pid.begin(), pid.end(), gen);
      std::vector<std::pair<PetscInt64, PetscInt64>> want, got;
      for (size_t k = 0; k < binned.i.size(); k++)
        if (binned.i[k] < nowned || binned.j[k] < nowned)
          want.push_back({std::min(pid[binned.i[k]], pid[binned.j[k]]), std::max(pid[binned.i[k]], pid[binned.j[k]])});
      std::sort(want.begin(), want.end());
      PairList ordered = binned;
      PetscCall(PairListOrder(ordered, nowned, pid.data()));
      bool first_smaller = true;
      for (size_t k = 0; k < ordered.i.size(); k++) {
        got.push_back({pid[ordered.i[k]], pid[ordered.j[k]]});
        first_smaller = first_smaller && pid[ordered.i[k]] < pid[ordered.j[k]];
      }
      Verdict("pair order by ids as a full sort gives, ghost-ghost pairs dropped",
              got == want && first_smaller && want.size() < binned.i.size());
    }
    // h grown past the cells (-mcsph_smoothing_length density): 2 h_max + skin wider than a cell, the search spans
    // as many cells on each side as that needs (in the periodic case more than half the cells: each visited once).
    {
      std::vector<PetscReal> hg(n);
      PetscReal              hgmax = 0.0;
      for (PetscInt p = 0; p < n; p++) hgmax = std::max(hgmax, hg[p] = h[p] * (1.0 + 0.8 * U(gen)));
      PairList wide, ref;
      wide.stencil = (PetscInt)std::ceil((kernel::kSupport * hgmax + skin) / std::min(dom.cell[0], dom.cell[1]));
      PetscCall(PairListBuild(dom, cl, n, x.data(), hg.data(), skin, wide));
      PetscCall(PairListBuildBruteForce(dom, n, x.data(), hg.data(), skin, ref));
      std::set<std::pair<PetscInt, PetscInt>> c, d;
      for (size_t k = 0; k < wide.i.size(); k++) c.insert({wide.i[k], wide.j[k]});
      for (size_t k = 0; k < ref.i.size(); k++) d.insert({ref.i[k], ref.j[k]});
      Verdict("h grown past the cells: binned (two cells each side) and brute-force pair sets identical",
              wide.stencil == 2 && c == d && c.size() == wide.i.size());
      // A list built with h_build stays complete while each particle's move plus its h growth stays below skin/2,
      // and is stale once one particle's h grows more.
      wide.h_build             = hg;
      std::vector<Vec2>      y = x;
      std::vector<PetscReal> hn(n);
      for (PetscInt p = 0; p < n; p++) {
        const double ang = 2 * PETSC_PI * U(gen), r = 0.24 * skin * U(gen);
        y[p] = {std::min(std::max(x[p].x + r * std::cos(ang), dom.lo[0]), dom.hi[0] - 1e-9),
                x[p].y + r * std::sin(ang)};
        if (periodic) y[p].y -= dom.Length(1) * std::floor((y[p].y - dom.lo[1]) / dom.Length(1));
        else y[p].y = std::min(std::max(y[p].y, dom.lo[1]), dom.hi[1] - 1e-9);
        hn[p] = hg[p] + 0.25 * skin * U(gen);
      }
      PairList fresh;
      PetscCall(PairListBuildBruteForce(dom, n, y.data(), hn.data(), 0.0, fresh));
      Verdict("list with skin still complete after moves plus h growth below skin/2",
              Active(dom, wide, y, hn) == Active(dom, fresh, y, hn) &&
                !PairListStale(dom, wide, n, y.data(), hn.data()));
      hn[n / 2] = hg[n / 2] + 0.51 * skin;
      Verdict("list stale once one particle's h grows by more than skin/2",
              PairListStale(dom, wide, n, x.data(), hn.data()));
    }
    // Move every particle by less than skin/2 and compare the active pairs of the old list with a fresh search.
    std::vector<Vec2> y = x;
    for (PetscInt p = 0; p < n; p++) {
      const double ang = 2 * PETSC_PI * U(gen), r = 0.49 * skin * U(gen);
      y[p] = {std::min(std::max(x[p].x + r * std::cos(ang), dom.lo[0]), dom.hi[0] - 1e-9), x[p].y + r * std::sin(ang)};
      if (periodic) y[p].y -= dom.Length(1) * std::floor((y[p].y - dom.lo[1]) / dom.Length(1));
      else y[p].y = std::min(std::max(y[p].y, dom.lo[1]), dom.hi[1] - 1e-9);
    }
    PairList fresh;
    PetscCall(PairListBuildBruteForce(dom, n, y.data(), h.data(), 0.0, fresh));
    Verdict("list with skin still complete after moves below skin/2",
            Active(dom, binned, y, h) == Active(dom, fresh, y, h) &&
              !PairListStale(dom, binned, n, y.data(), h.data()));
  }
  // A small body in a domain sized for a long run (the margin for the fastest particle): the cell list spans the
  // cells the particles occupy, not the domain's, and still finds every pair; a periodic direction keeps all cells.
  for (int periodic = 0; periodic < 2; periodic++) {
    const PetscInt         n = 400;
    const PetscReal        h = 1.3, skin = 0.4 * h, side = kernel::kSupport * h + skin;
    Domain                 dom;
    std::vector<Vec2>      x(n);
    std::vector<PetscReal> hv(n, h);
    dom.lo[0]       = -2000.0;
    dom.lo[1]       = periodic ? 0.0 : -1500.0;
    dom.hi[0]       = 2000.0;
    dom.hi[1]       = periodic ? 30.0 : 1500.0;
    dom.periodic[1] = periodic ? PETSC_TRUE : PETSC_FALSE;
    for (int d = 0; d < 2; d++) {
      dom.ncell[d] = (PetscInt)std::floor(dom.Length(d) / side);
      dom.cell[d]  = dom.Length(d) / dom.ncell[d];
    }
    for (PetscInt p = 0; p < n; p++) x[p] = {10.0 + 20.0 * U(gen), periodic ? 30.0 * U(gen) * 0.999999 : 5.0 * U(gen)};
    CellList cl;
    PairList binned, brute;
    PetscCall(CellListBuild(dom, n, x.data(), cl));
    PetscCall(PairListBuild(dom, cl, n, x.data(), hv.data(), skin, binned));
    PetscCall(PairListBuildBruteForce(dom, n, x.data(), hv.data(), skin, brute));
    std::set<std::pair<PetscInt, PetscInt>> a, b;
    for (size_t k = 0; k < binned.i.size(); k++) a.insert({binned.i[k], binned.j[k]});
    for (size_t k = 0; k < brute.i.size(); k++) b.insert({brute.i[k], brute.j[k]});
    const bool spans = cl.n[0] <= (PetscInt)(20.0 / dom.cell[0]) + 2 &&
      (periodic ? cl.n[1] == dom.ncell[1] : cl.n[1] <= (PetscInt)(5.0 / dom.cell[1]) + 2);
    Verdict(periodic ? "small body, y-periodic: cells of the body only in x, pair sets identical"
                     : "small body in a wide domain: cells of the body only, pair sets identical",
            spans && a == b && a.size() == binned.i.size() && !a.empty());
  }
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
TEST*/
