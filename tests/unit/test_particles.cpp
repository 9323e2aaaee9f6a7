// Checks the particle layer (include/mcsph/particles.hpp: DMSwarm with its DMDA cell DM, halo, ghosts, pair lists)
// on its own: no Sim, no case, no bodies. One random cloud (the same on any number of ranks: every rank draws all of
// it from one seed and inserts the particles with id % size == rank, wherever they lie, so that migration must move
// most of them, many beyond the neighbouring ranks) over a domain periodic in y, with clusters at the centre (where
// the four regions of a 2 x 2 layout meet) and against both periodic edges; h varies by +-10 %. After ParticlesMigrate
// and ParticlesBuildNeighbours, and again after every particle has moved by up to a third of the reach (across rank
// borders and the periodic edge) and the layer has been rebuilt by ParticlesUpdateNeighbours:
// - no particle is lost or duplicated (the ids over all ranks are exactly those inserted), and each lies in the region
//   of the rank that owns it;
// - the constant ghost arrays (x, m, h, body, pid) hold the owners' values, each ghost comes from another rank and
//   appears once; after HaloUpdateField (one field of each type) and HaloUpdateFields (several packed into one
//   exchange) every ghost carries its owner's values;
// - the pairs each rank holds (owned-owned and owned-ghost, by particle id) are exactly the pairs of the brute-force
//   global set within the cut-off 2 h_ij + skin that have an end it owns, in particle-id order, and the pair geometry
//   keeps exactly those within 2 h_ij;
// - the global number of pairs within the cut-off is printed: the same on every rank count.
// Run on 1, 2, 3 and 4 ranks (4 as a 2 x 2 layout, whose corner particles need the diagonal rank, and as a row of 4)
// with one expected output; another instance puts the cloud in the left part of a row of 4, leaving ranks empty.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>
#include <petscsys.h>
#include "mcsph/halo.hpp"
#include "mcsph/kernels/kernel.hpp"
#include "mcsph/neighbours.hpp"
#include "mcsph/particles.hpp"
#include "mcsph/swarm.hpp"

using namespace mcsph;

namespace {
PetscErrorCode Verdict(const char *what, bool ok)
{
  PetscBool l = ok ? PETSC_TRUE : PETSC_FALSE, g;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Allreduce(&l, &g, 1, MPIU_BOOL, MPI_LAND, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, g ? "yes" : "no"));
  PetscFunctionReturn(0);
}

// Values of each particle that depend only on its id, so that a ghost can be checked against its owner's.
Vec2 VOf(PetscInt64 p)
{
  return {1.0 + (double)p, -2.0 * (double)p};
}
PetscReal POf(PetscInt64 p)
{
  return 3.0e6 + 0.5 * (double)p;
}
PetscReal RhoOf(PetscInt64 p)
{
  return 2700.0 + (double)p;
}
Stress SOf(PetscInt64 p)
{
  return {(double)p, -(double)p, 2.0 * (double)p, 0.25 * (double)p};
}

// Gathers one value per owned particle from every rank (rank order).
template <class T>
PetscErrorCode Gather(const std::vector<T> &local, std::vector<T> &all, const std::vector<int> &counts,
                      const std::vector<int> &displ)
{
  const int        w = (int)(sizeof(T) / sizeof(PetscReal));
  std::vector<int> c(counts), d(displ);
  PetscFunctionBeginUser;
  for (auto &q : c) q *= w;
  for (auto &q : d) q *= w;
  all.resize(displ.back());
  PetscCallMPI(MPI_Allgatherv((void *)local.data(), (int)local.size() * w, MPIU_REAL, all.data(), c.data(), d.data(),
                              MPIU_REAL, PETSC_COMM_WORLD));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckLayer(Particles P, PetscInt N, const char *when)
{
  PetscMPIInt   rank, size;
  PetscInt      n, Nnow;
  const Domain &dom = P->domain;
  Ghosted      &g   = P->ghost;
  char          msg[256];

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s:\n", when));
  PetscCall(ParticlesGetLocalSize(P, &n));
  PetscCall(ParticlesGetSize(P, &Nnow));
  const PetscInt ng = P->halo.ng, nx = n + ng;

  // The owned particles straight from the swarm, gathered: the brute-force reference.
  std::vector<Vec2>      lx(n);
  std::vector<PetscReal> lh(n), lm(n), lid(n), lbody(n);
  {
    Field<Vec2>       x;
    Field<PetscReal>  h, m;
    Field<PetscInt>   body;
    Field<PetscInt64> pid;
    PetscCall(x.Get(P->swarm, field::x));
    PetscCall(h.Get(P->swarm, field::h));
    PetscCall(m.Get(P->swarm, field::m));
    PetscCall(body.Get(P->swarm, field::body));
    PetscCall(pid.Get(P->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++) {
      lx[i]    = x[i];
      lh[i]    = h[i];
      lm[i]    = m[i];
      lid[i]   = (PetscReal)pid[i]; // exact: ids are small
      lbody[i] = (PetscReal)body[i];
    }
  }
  std::vector<int> counts(size), displ(size + 1, 0);
  int              nl = (int)n;
  PetscCallMPI(MPI_Allgather(&nl, 1, MPI_INT, counts.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  for (int r = 0; r < size; r++) displ[r + 1] = displ[r] + counts[r];
  std::vector<Vec2>      ax;
  std::vector<PetscReal> ah, am, aid, abody;
  PetscCall(Gather(lx, ax, counts, displ));
  PetscCall(Gather(lh, ah, counts, displ));
  PetscCall(Gather(lm, am, counts, displ));
  PetscCall(Gather(lid, aid, counts, displ));
  PetscCall(Gather(lbody, abody, counts, displ));
  // By particle id: index into the gathered arrays and owner.
  std::vector<PetscInt> at(N, -1);
  std::vector<int>      owner(N, -1);
  bool                  ids_ok = Nnow == N && displ[size] == N;
  for (int r = 0; r < size && ids_ok; r++)
    for (int k = displ[r]; k < displ[r + 1]; k++) {
      const PetscInt64 p = (PetscInt64)aid[k];
      if (p < 0 || p >= N || at[p] >= 0) {
        ids_ok = false;
        break;
      }
      at[p]    = k;
      owner[p] = r;
    }
  PetscCall(Verdict("  no particle lost or duplicated", ids_ok));
  PetscCheck(ids_ok, PETSC_COMM_WORLD, PETSC_ERR_PLIB, "particles lost: the remaining checks need every id");
  bool in_region = true;
  for (PetscInt i = 0; i < n; i++)
    if (HaloOwnerOf(P, lx[i]) != rank || !dom.Contains(lx[i])) in_region = false;
  PetscCall(Verdict("  every particle lies in its owner's region", in_region));

  // The constant ghost arrays of the build, and where the ghosts come from.
  bool build_ok = (PetscInt)g.x.size() >= nx && (PetscInt)g.h.size() >= nx && (PetscInt)g.m.size() >= nx &&
    (PetscInt)g.body.size() >= nx && (PetscInt)g.pid.size() >= nx;
  bool foreign = true, once = true;
  if (build_ok) {
    std::set<PetscInt64> seen;
    for (PetscInt k = 0; k < nx; k++) {
      const PetscInt64 p = g.pid[k];
      if (p < 0 || p >= N) {
        build_ok = false;
        break;
      }
      const PetscInt a = at[p];
      if (ax[a].x != g.x[k].x || ax[a].y != g.x[k].y || ah[a] != g.h[k] || am[a] != g.m[k] ||
          (PetscInt)abody[a] != g.body[k])
        build_ok = false;
      if (k < n && (owner[p] != rank || lid[k] != (PetscReal)p)) build_ok = false;
      if (k >= n && owner[p] == rank) foreign = false;
      if (!seen.insert(p).second) once = false;
    }
  }
  PetscCall(Verdict("  ghosts carry their owners' x, m, h, body and id after the build", build_ok));
  PetscCall(Verdict("  ghosts come from other ranks only, each once", foreign && once));

  // Refreshes: one field of each type alone, then several packed.
  {
    Field<Vec2>       v, vs;
    Field<PetscReal>  p, rho;
    Field<Stress>     S;
    Field<PetscInt64> pid;
    PetscCall(pid.Get(P->swarm, field::pid));
    PetscCall(v.Get(P->swarm, field::v));
    PetscCall(vs.Get(P->swarm, field::v_star));
    PetscCall(p.Get(P->swarm, field::p));
    PetscCall(rho.Get(P->swarm, field::rho));
    PetscCall(S.Get(P->swarm, field::S));
    for (PetscInt i = 0; i < n; i++) {
      v[i]   = VOf(pid[i]);
      vs[i]  = {-VOf(pid[i]).x, 7.0};
      p[i]   = POf(pid[i]);
      rho[i] = RhoOf(pid[i]);
      S[i]   = SOf(pid[i]);
    }
  }
  bool single = true, packed = true;
  {
    std::vector<Vec2>       v;
    std::vector<PetscReal>  p;
    std::vector<Stress>     S;
    std::vector<PetscInt64> pid;
    PetscCall(HaloUpdateField(P, field::v, v));
    PetscCall(HaloUpdateField(P, field::p, p));
    PetscCall(HaloUpdateField(P, field::S, S));
    PetscCall(HaloUpdateField(P, field::pid, pid));
    single = (PetscInt)v.size() >= nx && (PetscInt)p.size() >= nx && (PetscInt)S.size() >= nx &&
      (PetscInt)pid.size() >= nx;
    for (PetscInt k = 0; single && k < nx; k++) {
      const PetscInt64 q = g.pid[k];
      const Vec2       a = VOf(q);
      const Stress     b = SOf(q);
      single = pid[k] == q && v[k].x == a.x && v[k].y == a.y && p[k] == POf(q) && S[k].xx == b.xx && S[k].xy == b.xy &&
        S[k].yy == b.yy && S[k].zz == b.zz;
    }
  }
  {
    std::vector<Vec2>      v, vs;
    std::vector<PetscReal> p, rho;
    std::vector<Stress>    S;
    PetscCall(HaloUpdateFields(P,
                               {
                                 {field::v,      v  },
                                 {field::rho,    rho},
                                 {field::S,      S  },
                                 {field::p,      p  },
                                 {field::v_star, vs }
    }));
    packed = (PetscInt)v.size() >= nx && (PetscInt)p.size() >= nx && (PetscInt)S.size() >= nx &&
      (PetscInt)rho.size() >= nx && (PetscInt)vs.size() >= nx;
    for (PetscInt k = 0; packed && k < nx; k++) {
      const PetscInt64 q = g.pid[k];
      const Vec2       a = VOf(q);
      const Stress     b = SOf(q);
      packed             = v[k].x == a.x && v[k].y == a.y && vs[k].x == -a.x && vs[k].y == 7.0 && p[k] == POf(q) &&
        rho[k] == RhoOf(q) && S[k].xx == b.xx && S[k].xy == b.xy && S[k].yy == b.yy && S[k].zz == b.zz;
    }
  }
  PetscCall(Verdict("  ghosts carry their owners' values after HaloUpdateField", single));
  PetscCall(Verdict("  ghosts carry their owners' values after HaloUpdateFields", packed));

  // Pairs: brute force over every pair of the global cloud.
  std::set<std::pair<PetscInt64, PetscInt64>> expect, held, expect_active, active;
  PetscInt                                    total = 0, periodic = 0, cross = 0;
  const PetscReal                             skin = P->pairs.skin;
  for (PetscInt a = 0; a < N; a++)
    for (PetscInt b = a + 1; b < N; b++) {
      const PetscInt  ia = at[a], ib = at[b];
      const PetscReal hij = 0.5 * (ah[ia] + ah[ib]), rc = kernel::kSupport * hij + skin;
      const Vec2      d  = dom.Separation(ax[ia], ax[ib]);
      const PetscReal r2 = Norm2(d);
      if (r2 >= rc * rc) continue;
      total++;
      if (std::abs(ax[ia].y - ax[ib].y) > 0.5 * dom.Length(1)) periodic++;
      if (owner[a] != owner[b]) cross++;
      if (owner[a] != rank && owner[b] != rank) continue;
      expect.insert({a, b});
      if (r2 < kernel::kSupport * kernel::kSupport * hij * hij && r2 > 0.0) expect_active.insert({a, b});
    }
  const PairList &pl      = P->pairs;
  bool            ordered = true;
  for (size_t k = 0; k < pl.i.size(); k++) {
    const PetscInt64 p = g.pid[pl.i[k]], q = g.pid[pl.j[k]];
    held.insert({std::min(p, q), std::max(p, q)});
    if (k > 0 && !(std::make_pair(g.pid[pl.i[k - 1]], g.pid[pl.j[k - 1]]) < std::make_pair(p, q))) ordered = false;
  }
  PetscCall(Verdict("  each rank holds exactly the brute-force pairs with an end it owns",
                    held == expect && held.size() == pl.i.size()));
  PetscCall(Verdict("  pair list in particle-id order", ordered));
  {
    PairGeometry geom;
    PetscCall(PairGeometryCompute(dom, pl, g.x.data(), g.h.data(), geom));
    for (size_t k = 0; k < geom.i.size(); k++)
      active.insert({std::min(g.pid[geom.i[k]], g.pid[geom.j[k]]), std::max(g.pid[geom.i[k]], g.pid[geom.j[k]])});
    PetscCall(Verdict("  the pair geometry keeps exactly the brute-force pairs within 2 h_ij",
                      active == expect_active && active.size() == geom.i.size()));
  }
  PetscCall(Verdict("  pairs across the periodic edge present", periodic > 0));
  PetscCall(Verdict("  pairs across ranks present when there are several", size == 1 || cross > 0));
  PetscCall(PetscSNPrintf(msg, sizeof(msg), "  pairs within the cut-off: %" PetscInt_FMT "\n", total));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s", msg));
  PetscFunctionReturn(0);
}
} // namespace

int main(int argc, char **argv)
{
  Particles   P;
  PetscMPIInt rank, size;
  PetscInt    N     = 900;
  PetscReal   xfrac = 1.0; // the cloud's share of the domain's width (the rest stays empty)
  PetscBool   reordered;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &N, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-cloud_fraction", &xfrac, NULL));

  // Spacing dx, h = 1.3 dx +- 10 %; cells of one reach (kernel support of the largest h plus the skin).
  const PetscReal dx = 1.0e-4, hmax = 1.1 * 1.3 * dx, skin = 0.2 * hmax, reach = kernel::kSupport * hmax + skin;
  Domain          dom;
  dom.lo[0]       = 0.0;
  dom.hi[0]       = 40.0 * dx;
  dom.lo[1]       = -10.0 * dx;
  dom.hi[1]       = 20.0 * dx;
  dom.periodic[1] = PETSC_TRUE;
  for (int d = 0; d < 2; d++) {
    dom.ncell[d] = std::max((PetscInt)1, (PetscInt)std::floor(dom.Length(d) / reach));
    dom.cell[d]  = dom.Length(d) / dom.ncell[d];
  }
  PetscCall(ParticlesCreate(PETSC_COMM_WORLD, &P));
  PetscCall(ParticlesSetFields(P, true, false)); // S registered (a four-real field for the halo), e not
  PetscCall(ParticlesSetUp(P, dom, reach, skin));

  // The same cloud on every rank count: all ranks draw every particle, each inserts those with id % size == rank.
  {
    std::mt19937                           gen(31415);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Vec2                             centre{dom.lo[0] + 0.5 * dom.Length(0), dom.lo[1] + 0.5 * dom.Length(1)};
    const PetscReal                        width = xfrac * dom.Length(0);
    std::vector<Vec2>                      xs(N);
    std::vector<PetscReal>                 hs(N), ms(N);
    for (PetscInt k = 0; k < N; k++) {
      Vec2 p;
      if (k % 10 == 0) p = {centre.x + reach * (2 * U(gen) - 1), centre.y + reach * (2 * U(gen) - 1)};
      else if (k % 10 == 1) p = {dom.lo[0] + U(gen) * width, dom.hi[1] - 1e-3 * reach * U(gen)};
      else if (k % 10 == 2) p = {dom.lo[0] + U(gen) * width, dom.lo[1] + 1e-3 * reach * U(gen)};
      else p = {dom.lo[0] + U(gen) * width, dom.lo[1] + U(gen) * dom.Length(1)};
      if (xfrac < 1.0) p.x = std::min(p.x, dom.lo[0] + width); // the centre cluster too
      p.x   = std::min(std::max(p.x, dom.lo[0]), dom.hi[0] - 1e-9 * reach);
      p.y   = std::min(std::max(p.y, dom.lo[1]), dom.hi[1] - 1e-9 * reach);
      xs[k] = p;
      hs[k] = 1.3 * dx * (1.0 + 0.1 * (2 * U(gen) - 1));
      ms[k] = 2700.0 * dx * dx * (1.0 + 0.05 * (2 * U(gen) - 1));
    }
    std::vector<PetscInt> mine;
    for (PetscInt k = rank; k < N; k += size) mine.push_back(k);
    PetscInt first;
    PetscCall(ParticlesAddPoints(P, (PetscInt)mine.size(), &first));
    Field<Vec2>       x, v, vp, vs, xst;
    Field<PetscReal>  h, m, rho, p;
    Field<PetscInt>   body;
    Field<PetscInt64> pid;
    Field<Stress>     S;
    PetscCall(x.Get(P->swarm, field::x));
    PetscCall(v.Get(P->swarm, field::v));
    PetscCall(vp.Get(P->swarm, field::v_prev));
    PetscCall(vs.Get(P->swarm, field::v_star));
    PetscCall(xst.Get(P->swarm, field::x_star));
    PetscCall(h.Get(P->swarm, field::h));
    PetscCall(m.Get(P->swarm, field::m));
    PetscCall(rho.Get(P->swarm, field::rho));
    PetscCall(p.Get(P->swarm, field::p));
    PetscCall(S.Get(P->swarm, field::S));
    PetscCall(body.Get(P->swarm, field::body));
    PetscCall(pid.Get(P->swarm, field::pid));
    for (size_t a = 0; a < mine.size(); a++) {
      const PetscInt q = first + (PetscInt)a, k = mine[a];
      x[q] = xst[q] = xs[k];
      v[q] = vp[q] = vs[q] = {0.0, 0.0};
      h[q]                 = hs[k];
      m[q]                 = ms[k];
      rho[q]               = 2700.0;
      p[q]                 = 0.0;
      S[q]                 = {0.0, 0.0, 0.0, 0.0};
      body[q]              = (PetscInt)(k % 3);
      pid[q]               = k;
    }
  }
  PetscCall(ParticlesMigrate(P, &reordered));
  PetscCall(ParticlesBuildNeighbours(P));
  PetscCall(CheckLayer(P, N, "after the first migration and build"));

  // Every particle moves by up to a third of the reach (x kept inside the domain, y wrapped by the migration); the
  // layer, marked stale as the step's finiteness check would, is rebuilt by ParticlesUpdateNeighbours.
  {
    Field<Vec2>       x;
    Field<PetscInt64> pid;
    PetscInt          n;
    PetscCall(ParticlesGetLocalSize(P, &n));
    PetscCall(x.Get(P->swarm, field::x));
    PetscCall(pid.Get(P->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++) {
      std::mt19937                           gen(1000 + (unsigned)pid[i]); // by id: the same moves on any rank count
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      const PetscReal                        s = reach / 3.0;
      x[i].x = std::min(std::max(x[i].x + s * U(gen), dom.lo[0]), dom.hi[0] - 1e-9 * reach);
      x[i].y += s * U(gen);
    }
  }
  P->halo.stale = PETSC_TRUE;
  PetscCall(ParticlesUpdateNeighbours(P));
  PetscCall(CheckLayer(P, N, "after the particles moved and the layer was rebuilt"));
  if (xfrac < 1.0) {
    PetscInt n, empty, gempty;
    PetscCall(ParticlesGetLocalSize(P, &n));
    empty = n == 0 ? 1 : 0;
    PetscCallMPI(MPI_Allreduce(&empty, &gempty, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ranks without particles: %" PetscInt_FMT "\n", gempty));
  }
  PetscCall(ParticlesDestroy(&P));
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: cloud
    nsize: {{1 2 3}}
    args: -malloc_dump
    output_file: output/test_particles_cloud.out
  test:
    suffix: corner
    nsize: 4
    args: -da_processors_x 2 -da_processors_y 2 -malloc_dump
    output_file: output/test_particles_cloud.out
  test:
    suffix: row
    nsize: 4
    args: -da_processors_x 4 -da_processors_y 1 -malloc_dump
    output_file: output/test_particles_cloud.out
  test:
    suffix: empty_ranks
    nsize: 4
    args: -da_processors_x 4 -da_processors_y 1 -cloud_fraction 0.4 -malloc_dump
TEST*/
