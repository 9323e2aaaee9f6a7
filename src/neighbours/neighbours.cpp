// Cell list, pair list and pair geometry (see neighbours.hpp). The binned finder and the brute-force finder must
// give the same pair set; tests/unit/test_neighbours.cpp checks it.
#include <algorithm>
#include "mcsph/neighbours.hpp"
#include "mcsph/kernels/cubic_spline.hpp"

namespace mcsph {
// The grid cell (ix, iy) of x, clamped to the grid.
static inline void GridCell(const Domain &dom, Vec2 x, PetscInt *cx, PetscInt *cy)
{
  PetscInt ix = (PetscInt)std::floor((x.x - dom.lo[0]) / dom.cell[0]);
  PetscInt iy = (PetscInt)std::floor((x.y - dom.lo[1]) / dom.cell[1]);
  *cx         = std::min(std::max(ix, (PetscInt)0), dom.ncell[0] - 1);
  *cy         = std::min(std::max(iy, (PetscInt)0), dom.ncell[1] - 1);
}

PetscErrorCode CellListBuild(const Domain &dom, PetscInt n, const Vec2 *x, CellList &cl)
{
  PetscInt lo[2] = {dom.ncell[0], dom.ncell[1]}, hi[2] = {-1, -1};

  PetscFunctionBeginUser;
  cl.cell_of.resize(n);
  for (PetscInt p = 0; p < n; p++) { // the grid cells first (kept in cell_of), then their range
    PetscInt c[2];
    GridCell(dom, x[p], &c[0], &c[1]);
    cl.cell_of[p] = c[1] * dom.ncell[0] + c[0];
    for (int d = 0; d < 2; d++) {
      lo[d] = std::min(lo[d], c[d]);
      hi[d] = std::max(hi[d], c[d]);
    }
  }
  for (int d = 0; d < 2; d++) {
    if (dom.periodic[d] || n == 0) { // a periodic direction keeps every cell: its neighbours wrap around the grid
      lo[d] = 0;
      hi[d] = n == 0 ? -1 : dom.ncell[d] - 1;
    }
    cl.lo[d] = lo[d];
    cl.n[d]  = hi[d] - lo[d] + 1;
  }
  const PetscInt nc = cl.n[0] * cl.n[1];
  cl.start.assign(nc + 1, 0);
  cl.order.resize(n);
  for (PetscInt p = 0; p < n; p++) {
    const PetscInt ix = cl.cell_of[p] % dom.ncell[0], iy = cl.cell_of[p] / dom.ncell[0];
    cl.cell_of[p] = (iy - cl.lo[1]) * cl.n[0] + (ix - cl.lo[0]);
    cl.start[cl.cell_of[p] + 1]++;
  }
  for (PetscInt c = 0; c < nc; c++) cl.start[c + 1] += cl.start[c];
  std::vector<PetscInt> fill(cl.start.begin(), cl.start.end() - 1);
  for (PetscInt p = 0; p < n; p++) cl.order[fill[cl.cell_of[p]]++] = p;
  PetscFunctionReturn(0);
}

static inline bool WithinCutoff(const Domain &dom, const Vec2 *x, const PetscReal *h, PetscInt i, PetscInt j,
                                PetscReal skin)
{
  const PetscReal rc = kernel::kSupport * 0.5 * (h[i] + h[j]) + skin;
  return Norm2(dom.Separation(x[i], x[j])) < rc * rc;
}

PetscErrorCode PairListBuild(const Domain &dom, const CellList &cl, PetscInt n, const Vec2 *x, const PetscReal *h,
                             PetscReal skin, PairList &pl)
{
  PetscFunctionBeginUser;
  // Room for the last list and an eighth more, growing by an eighth when full: push_back past the capacity would
  // double it, and the list changes little between builds.
  const size_t last = pl.i.size();
  pl.i.clear();
  pl.j.clear();
  pl.i.reserve(last + last / 8);
  pl.j.reserve(last + last / 8);
  for (PetscInt cy = 0; cy < cl.n[1]; cy++) {
    for (PetscInt cx = 0; cx < cl.n[0]; cx++) {
      const PetscInt        c = cy * cl.n[0] + cx;
      // Visit each neighbouring cell once: in a periodic direction with fewer than 2 k + 1 cells two offsets can
      // name the same cell, so collect the distinct ones first.
      const PetscInt        k = pl.stencil;
      PetscInt              nb9[9], nnb = 0;
      std::vector<PetscInt> nbk;
      if (k > 1) nbk.resize((2 * k + 1) * (2 * k + 1));
      PetscInt *nb = k > 1 ? nbk.data() : nb9;
      for (PetscInt oy = -k; oy <= k; oy++) {
        for (PetscInt ox = -k; ox <= k; ox++) {
          PetscInt ix = cx + ox, iy = cy + oy; // local cells (a periodic direction: local = grid)
          if (dom.periodic[0]) ix = ((ix % dom.ncell[0]) + dom.ncell[0]) % dom.ncell[0];
          if (dom.periodic[1]) iy = ((iy % dom.ncell[1]) + dom.ncell[1]) % dom.ncell[1];
          if (ix < 0 || iy < 0 || ix >= cl.n[0] || iy >= cl.n[1]) continue; // no particle beyond the range
          const PetscInt d = iy * cl.n[0] + ix;
          if (d < c) continue; // each unordered cell pair once
          if (std::find(nb, nb + nnb, d) == nb + nnb) nb[nnb++] = d;
        }
      }
      for (PetscInt t = 0; t < nnb; t++) {
        const PetscInt d = nb[t];
        for (PetscInt a = cl.start[c]; a < cl.start[c + 1]; a++) {
          const PetscInt p  = cl.order[a];
          const PetscInt b0 = d == c ? a + 1 : cl.start[d];
          for (PetscInt b = b0; b < cl.start[d + 1]; b++) {
            const PetscInt q = cl.order[b];
            if (WithinCutoff(dom, x, h, p, q, skin)) {
              if (pl.i.size() == pl.i.capacity()) {
                pl.i.reserve(pl.i.size() + pl.i.size() / 8 + 1024);
                pl.j.reserve(pl.i.capacity());
              }
              pl.i.push_back(std::min(p, q));
              pl.j.push_back(std::max(p, q));
            }
          }
        }
      }
    }
  }
  pl.x_build.assign(x, x + n);
  pl.skin    = skin;
  pl.npoints = n;
  PetscFunctionReturn(0);
}

PetscErrorCode PairListOrder(PairList &pl, PetscInt nowned, const PetscInt64 *pid)
{
  const PetscInt        npts = pl.npoints;
  std::vector<PetscInt> by_pid(npts), rank(npts), start(npts + 1, 0), fill;
  std::vector<PetscInt> oi, oj;

  PetscFunctionBeginUser;
  // The order is (pid_i, pid_j) ascending with pid_i < pid_j. A bucket sort gives it in O(pairs): the points ranked
  // by id once, the pairs counted into the bucket of their first point, then each bucket (a particle's few
  // neighbours) sorted by the second id. A full sort of the pairs cost more than building them.
  for (PetscInt p = 0; p < npts; p++) by_pid[p] = p;
  std::sort(by_pid.begin(), by_pid.end(), [pid](PetscInt a, PetscInt b) { return pid[a] < pid[b]; });
  for (PetscInt r = 0; r < npts; r++) rank[by_pid[r]] = r;
  auto first = [&](size_t k) { return pid[pl.i[k]] < pid[pl.j[k]] ? pl.i[k] : pl.j[k]; };
  auto keep = [&](size_t k) { return pl.i[k] < nowned || pl.j[k] < nowned; }; // both ghosts: their owners hold the pair
  for (size_t k = 0; k < pl.i.size(); k++)
    if (keep(k)) start[rank[first(k)] + 1]++;
  for (PetscInt r = 0; r < npts; r++) start[r + 1] += start[r];
  fill.assign(start.begin(), start.end() - 1);
  oi.resize(start[npts]);
  oj.resize(start[npts]);
  for (size_t k = 0; k < pl.i.size(); k++) {
    if (!keep(k)) continue;
    const PetscInt a = first(k), b = a == pl.i[k] ? pl.j[k] : pl.i[k], slot = fill[rank[a]]++;
    oi[slot] = a;
    oj[slot] = b;
  }
  for (PetscInt r = 0; r < npts; r++)
    std::sort(oj.begin() + start[r], oj.begin() + start[r + 1],
              [pid](PetscInt a, PetscInt b) { return pid[a] < pid[b]; });
  pl.i.swap(oi);
  pl.j.swap(oj);
  if ((PetscInt)pl.x_build.size() > nowned) pl.x_build.resize(nowned);
  if ((PetscInt)pl.h_build.size() > nowned) pl.h_build.resize(nowned);
  PetscFunctionReturn(0);
}

PetscErrorCode PairListBuildBruteForce(const Domain &dom, PetscInt n, const Vec2 *x, const PetscReal *h, PetscReal skin,
                                       PairList &pl)
{
  PetscFunctionBeginUser;
  pl.i.clear();
  pl.j.clear();
  for (PetscInt p = 0; p < n; p++)
    for (PetscInt q = p + 1; q < n; q++)
      if (WithinCutoff(dom, x, h, p, q, skin)) {
        pl.i.push_back(p);
        pl.j.push_back(q);
      }
  pl.x_build.assign(x, x + n);
  pl.skin    = skin;
  pl.npoints = n;
  PetscFunctionReturn(0);
}

bool PairListStale(const Domain &dom, const PairList &pl, PetscInt n, const Vec2 *x, const PetscReal *h)
{
  if ((PetscInt)pl.x_build.size() != n) return true;
  if (!pl.h_build.empty()) {
    if ((PetscInt)pl.h_build.size() != n) return true;
    for (PetscInt p = 0; p < n; p++)
      if (std::sqrt(Norm2(dom.Separation(x[p], pl.x_build[p]))) + std::max((PetscReal)0.0, h[p] - pl.h_build[p]) >
          0.5 * pl.skin)
        return true;
    return false;
  }
  const PetscReal lim = 0.25 * pl.skin * pl.skin; // (skin/2)^2: two particles closing by at most skin in total
  for (PetscInt p = 0; p < n; p++)
    if (Norm2(dom.Separation(x[p], pl.x_build[p])) > lim) return true;
  return false;
}

// grad_i W_ij for one pair at positions x, or false when the pair does not interact (|x_ij| >= 2 h_ij, or the two
// particles coincide and the gradient vanishes).
// inv_h holds 1/h of every particle, so that pairs of equal h (all of them in a uniform body) need no division
// for 1/h_ij.
static inline bool PairGradient(const Domain &dom, KernelType kern, const Vec2 *x, const PetscReal *h,
                                const PetscReal *inv_h, PetscInt i, PetscInt j, Vec2 *gradW)
{
  const Vec2      d   = dom.Separation(x[i], x[j]);
  const PetscReal hij = 0.5 * (h[i] + h[j]);
  const PetscReal r2 = Norm2(d), rc = kernel::kSupport * hij;
  if (!(r2 < rc * rc && r2 > 0.0)) return false;
  *gradW = KernelFFromR2(kern, r2, h[i] == h[j] ? inv_h[i] : 1.0 / hij) * d;
  return true;
}

static void InverseH(const PetscReal *h, size_t n, std::vector<PetscReal> &inv_h)
{
  ResizeDiscard(inv_h, n);
  for (size_t p = 0; p < n; p++) inv_h[p] = 1.0 / h[p];
}

PetscErrorCode PairGeometryCompute(const Domain &dom, const PairList &pl, const Vec2 *x, const PetscReal *h,
                                   PairGeometry &g)
{
  // The active pairs are about two thirds of the list's. They are found a block of the list at a time and appended,
  // so the arrays hold the active pairs, not the list's: when a block would not fit, the capacity is set to the
  // active fraction so far extrapolated over the list, with a small reserve.
  constexpr size_t kBlock = 1024;
  const size_t     np     = pl.i.size();
  PetscInt         bi[kBlock], bj[kBlock];
  Vec2             bg[kBlock];

  PetscFunctionBeginUser;
  InverseH(h, (size_t)pl.npoints, g.inv_h);
  g.i.clear();
  g.j.clear();
  g.gradW.clear();
  for (size_t k0 = 0; k0 < np; k0 += kBlock) {
    const size_t k1 = std::min(np, k0 + kBlock);
    size_t       b  = 0;
    for (size_t k = k0; k < k1; k++) {
      if (!PairGradient(dom, g.kernel, x, h, g.inv_h.data(), pl.i[k], pl.j[k], &bg[b])) continue;
      bi[b] = pl.i[k];
      bj[b] = pl.j[k];
      b++;
    }
    const size_t a = g.i.size();
    if (a + b > g.i.capacity()) {
      const size_t want = std::min(np, std::max(a + b, (size_t)((double)(a + b) * (double)np / (double)k1 * 1.02)));
      g.i.reserve(want);
      g.j.reserve(want);
      g.gradW.reserve(want);
    }
    g.i.insert(g.i.end(), bi, bi + b);
    g.j.insert(g.j.end(), bj, bj + b);
    g.gradW.insert(g.gradW.end(), bg, bg + b);
  }
  g.active = (PetscInt)g.i.size();
  PetscFunctionReturn(0);
}

PetscErrorCode PairGeometryUpdate(const Domain &dom, const PairGeometry &base, const Vec2 *x, const PetscReal *h,
                                  PairGeometry &g)
{
  const size_t np = base.i.size();

  PetscFunctionBeginUser;
  g.i.clear(); // the pairs are base's: stages index both geometries with base.i, base.j
  g.j.clear();
  ResizeDiscard(g.gradW, np);
  for (size_t k = 0; k < np; k++)
    if (!PairGradient(dom, base.kernel, x, h, base.inv_h.data(), base.i[k], base.j[k], &g.gradW[k]))
      g.gradW[k] = {0.0, 0.0};
  g.active = (PetscInt)np;
  PetscFunctionReturn(0);
}
} // namespace mcsph
