#pragma once
// Neighbour finding: a cell list on the cell DM's uniform grid, a half pair list (i < j) with a skin, the pair
// geometry (kernel gradients) of one configuration, and an O(N^2) reference finder kept for tests.
#include <cmath>
#include <vector>
#include <petscsys.h>
#include "mcsph/vec2.hpp"
#include "mcsph/kernels/kernel.hpp"

namespace mcsph {
// v sized n for an array the caller overwrites whole (its contents are not kept). std::vector::resize past the
// capacity doubles it and copies, holding old and new arrays at once, so an array resized every step to a size that
// wanders (the pairs of a configuration) would hold up to twice what it needs and peak at three times. Here a growth
// frees the old array before it takes the new one, with a sixteenth more room so that a slowly growing size does not
// reallocate every step.
template <class T>
void ResizeDiscard(std::vector<T> &v, size_t n)
{
  if (n > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 16);
  }
  v.resize(n);
}

// The rectangle covered by the cell DM, its cells (at least one kernel support plus skin wide) and periodicity.
struct Domain {
  PetscReal lo[2] = {0, 0}, hi[2] = {0, 0};
  PetscBool periodic[2] = {PETSC_FALSE, PETSC_FALSE};
  PetscInt  ncell[2]    = {1, 1};
  PetscReal cell[2]     = {1, 1};

  [[nodiscard]] PetscReal Length(int d) const noexcept { return hi[d] - lo[d]; }
  // Separation x_i - x_j under the minimum-image convention in periodic directions.
  [[nodiscard]] Vec2      Separation(Vec2 xi, Vec2 xj) const noexcept
  {
    Vec2 d = xi - xj;
    if (periodic[0]) d.x -= Length(0) * std::nearbyint(d.x / Length(0));
    if (periodic[1]) d.y -= Length(1) * std::nearbyint(d.y / Length(1));
    return d;
  }
  [[nodiscard]] bool Contains(Vec2 x) const noexcept
  {
    return x.x >= lo[0] && x.x < hi[0] && x.y >= lo[1] && x.y < hi[1];
  }
};

// Particles sorted by cell (counting sort) on the part of the domain's cell grid that holds them: the cells
// lo[d] .. lo[d] + n[d] - 1 of the grid in each direction (all of a periodic direction), so that a build costs the
// particles' extent, not the domain's. Local cell c = (iy - lo[1]) n[0] + (ix - lo[0]) holds the particles
// order[start[c] .. start[c+1]).
struct CellList {
  std::vector<PetscInt> start, order, cell_of;
  PetscInt              lo[2] = {0, 0}, n[2] = {0, 0};
};

struct PairList {
  std::vector<PetscInt>  i, j;
  std::vector<Vec2>      x_build; // positions of the owned particles when the list was built
  std::vector<PetscReal> h_build; // their smoothing lengths then, when h varies (empty: h is fixed)
  PetscReal              skin    = 0.0;
  PetscInt               npoints = 0; // points the list indexes: owned plus ghosts (halo.hpp)
  PetscInt               stencil = 1; // cells searched on each side: more than one when h outgrew the cells
};

// The pairs of the list that interact on one configuration (|x_ij| < 2 h_ij), compacted, with grad_i W_ij: every
// stage loops over these, so the list's skin costs only in this pass.
struct PairGeometry {
  std::vector<PetscInt>  i, j;
  std::vector<Vec2>      gradW;  // grad_i W_ij: the gradient in particle i's sums (B_i^-T grad_i W_ij when corrected)
  std::vector<Vec2>      gradWj; // empty, or (-mcsph_gradient_correction linear) B_j^-T grad_i W_ij for j's sums
  std::vector<PetscReal> inv_h;  // 1/h of every particle, for the pass that reuses these pairs
  KernelType             kernel = KernelType::CubicSpline;
  PetscInt               active = 0;
};

PetscErrorCode CellListBuild(const Domain &dom, PetscInt n, const Vec2 *x, CellList &cl);
// All pairs i < j with |x_ij| < 2 h_ij + skin, h_ij = (h_i + h_j)/2 (the symmetric average where spacings differ),
// searched over pl.stencil cells on each side of a particle's cell (cells narrower than 2 h_max + skin need more
// than one).
PetscErrorCode PairListBuild(const Domain &dom, const CellList &cl, PetscInt n, const Vec2 *x, const PetscReal *h,
                             PetscReal skin, PairList &pl);
PetscErrorCode PairListBuildBruteForce(const Domain &dom, PetscInt n, const Vec2 *x, const PetscReal *h, PetscReal skin,
                                       PairList &pl);
// Drops the pairs of two ghosts (points >= nowned) and orders the rest by the particle ids (i the smaller, then
// (pid_i, pid_j) ascending), so that every sum over a particle's neighbours runs in the same order whatever the
// rank layout and the local numbering: N ranks then reproduce one rank's arithmetic.
PetscErrorCode PairListOrder(PairList &pl, PetscInt nowned, const PetscInt64 *pid);
// True when some particle moved more than skin/2 since the list was built (then a pair could be missing); when h
// varies (pl.h_build), its displacement plus the growth of its h: a pair outside the list had |x_ij| >= 2 h_ij + skin
// at the build, so it cannot interact while |dx_i| + dh_i + |dx_j| + dh_j < skin.
[[nodiscard]] bool PairListStale(const Domain &dom, const PairList &pl, PetscInt n, const Vec2 *x, const PetscReal *h);
PetscErrorCode     PairGeometryCompute(const Domain &dom, const PairList &pl, const Vec2 *x, const PetscReal *h,
                                       PairGeometry &g);
// The geometry of a nearby configuration (r* of Eq. 23.3, one step's motion away) over the pairs active in base:
// a pair entering the support within the step is left out; its kernel gradient is O(((|v| dt)/h)^2) of the peak.
// g holds only the gradients, indexed like base (g.i and g.j stay empty).
PetscErrorCode     PairGeometryUpdate(const Domain &dom, const PairGeometry &base, const Vec2 *x, const PetscReal *h,
                                      PairGeometry &g);

// Whether g carries a gradient per particle (-mcsph_gradient_correction linear), and the gradient particle j's sums
// use for pair k, in i's convention (so that every stage keeps its signs): grad_i W_ij itself when not corrected.
[[nodiscard]] inline bool PairGeometryCorrected(const PairGeometry &g) noexcept
{
  return !g.gradWj.empty();
}
[[nodiscard]] inline Vec2 GradJ(const PairGeometry &g, size_t k) noexcept
{
  return g.gradWj.empty() ? g.gradW[k] : g.gradWj[k];
}
} // namespace mcsph
