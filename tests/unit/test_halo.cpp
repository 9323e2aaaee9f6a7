// Checks the particle halo (src/parallel/halo.cpp) against a brute-force global pair list: after scattering the
// particles of the periodic plate-impact scene to random places (plus a cluster at the point where four rank regions
// meet, and one at the periodic edge; most jump beyond the neighbouring ranks), migrating and building the halo, the
// pairs each rank holds (owned-owned and owned-ghost, by particle id) must be exactly the global pairs within the
// cut-off that have an end it owns, and every ghost must carry its owner's values after a halo update. A missed corner
// rank, a missed periodic image, a wrong rank region, a stale ghost or a particle lost on a long jump shows up as a
// "no". Run on 1 to 4 ranks (4 as a 2 x 2 layout, so that corner particles need the diagonal rank, and as a row of 4)
// with the same expected output; another instance puts two ranks over vacuum.
#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>
#include <petscsys.h>
#include "mcsph/sim.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/kernels/kernel.hpp"

using namespace mcsph;

static PetscErrorCode Verdict(const char *what, bool ok)
{
  PetscBool l = ok ? PETSC_TRUE : PETSC_FALSE, g;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Allreduce(&l, &g, 1, MPIU_BOOL, MPI_LAND, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, g ? "yes" : "no"));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  Sim         sim;
  PetscMPIInt rank, size;
  PetscBool   reordered, scatter = PETSC_TRUE;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-scatter", &scatter, NULL));
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(SimSetFromOptions(sim));
  PetscCall(SimSetUp(sim));
  const Domain &dom = sim->particles->domain;
  PetscInt      N;
  PetscCall(ParticlesGetSize(sim->particles, &N));
  if (scatter) {
    // Random places, then a cluster around the point where the regions of ranks 0 and 3 of a 2 x 2 layout meet,
    // and particles straddling the periodic edge in y. Each rank moves its own particles; migration sorts them out.
    std::mt19937                           gen(7 + rank);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    PetscInt                               n;
    Field<Vec2>                            x;
    Field<PetscInt64>                      pid;
    const RankRegion                      &r0 = sim->particles->halo.regions[0];
    const Vec2                             corner{r0.hi[0], r0.hi[1]};
    const PetscReal                        s = sim->particles->halo.reach;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    // Anywhere in the domain: most particles move beyond the neighbouring ranks, which ParticlesMigrate must handle.
    for (PetscInt i = 0; i < n; i++) {
      const PetscInt64 k = pid[i];
      Vec2             p;
      if (k % 10 == 0) p = {corner.x + s * (2 * U(gen) - 1), corner.y + s * (2 * U(gen) - 1)};
      else if (k % 10 == 1) p = {dom.lo[0] + U(gen) * dom.Length(0), dom.hi[1] - 1e-3 * s * U(gen)};
      else if (k % 10 == 2) p = {dom.lo[0] + U(gen) * dom.Length(0), dom.lo[1] + 1e-3 * s * U(gen)};
      else p = {dom.lo[0] + U(gen) * dom.Length(0), dom.lo[1] + U(gen) * dom.Length(1)};
      p.x  = std::min(std::max(p.x, dom.lo[0]), dom.hi[0] - 1e-9 * s);
      p.y  = std::min(std::max(p.y, dom.lo[1]), dom.hi[1] - 1e-9 * s);
      x[i] = p;
    }
    PetscCall(pid.Restore());
    PetscCall(x.Restore());
    PetscCall(ParticlesMigrate(sim->particles, &reordered));
    PetscCall(ParticlesBuildNeighbours(sim->particles));
  }
  PetscInt Nafter;
  PetscCall(ParticlesGetSize(sim->particles, &Nafter));
  PetscCall(Verdict("no particle lost in migration", Nafter == N));

  // Every particle's id, position and h on every rank: the brute-force reference.
  PetscInt n;
  PetscCall(ParticlesGetLocalSize(sim->particles, &n));
  std::vector<PetscInt64> lpid(sim->particles->ghost.pid.begin(), sim->particles->ghost.pid.begin() + n), apid(N);
  std::vector<Vec2>       lx(sim->particles->ghost.x.begin(), sim->particles->ghost.x.begin() + n), ax(N);
  std::vector<PetscReal>  lh(sim->particles->ghost.h.begin(), sim->particles->ghost.h.begin() + n), ah(N);
  std::vector<int>        counts(size), displ(size + 1, 0);
  int                     nl = (int)n;
  PetscCallMPI(MPI_Allgather(&nl, 1, MPI_INT, counts.data(), 1, MPI_INT, PETSC_COMM_WORLD));
  for (int r = 0; r < size; r++) displ[r + 1] = displ[r] + counts[r];
  PetscCallMPI(MPI_Allgatherv(lpid.data(), nl, MPIU_INT64, apid.data(), counts.data(), displ.data(), MPIU_INT64,
                              PETSC_COMM_WORLD));
  PetscCallMPI(
    MPI_Allgatherv(lh.data(), nl, MPIU_REAL, ah.data(), counts.data(), displ.data(), MPIU_REAL, PETSC_COMM_WORLD));
  {
    std::vector<int> c2(counts), d2(displ);
    for (auto &c : c2) c *= 2;
    for (auto &d : d2) d *= 2;
    PetscCallMPI(MPI_Allgatherv((PetscReal *)lx.data(), 2 * nl, MPIU_REAL, (PetscReal *)ax.data(), c2.data(), d2.data(),
                                MPIU_REAL, PETSC_COMM_WORLD));
  }
  std::vector<int> owner(N, -1);
  for (int r = 0; r < size; r++)
    for (int k = displ[r]; k < displ[r + 1]; k++) owner[apid[k]] = r;

  std::set<std::pair<PetscInt64, PetscInt64>> expect, held;
  PetscInt                                    periodic_pairs = 0, cross_pairs = 0;
  for (PetscInt a = 0; a < N; a++)
    for (PetscInt b = a + 1; b < N; b++) {
      const PetscReal rc = kernel::kSupport * 0.5 * (ah[a] + ah[b]) + sim->particles->pairs.skin;
      const Vec2      d  = dom.Separation(ax[a], ax[b]);
      if (Norm2(d) >= rc * rc) continue;
      const PetscInt64 p = std::min(apid[a], apid[b]), q = std::max(apid[a], apid[b]);
      if (owner[p] == rank || owner[q] == rank) expect.insert({p, q});
      if (std::abs((ax[a] - ax[b]).y) > 0.5 * dom.Length(1)) periodic_pairs++;
      if (owner[p] != owner[q]) cross_pairs++;
    }
  const PairList &pl = sim->particles->pairs;
  for (size_t k = 0; k < pl.i.size(); k++)
    held.insert({sim->particles->ghost.pid[pl.i[k]], sim->particles->ghost.pid[pl.j[k]]});
  PetscCall(Verdict("each rank holds exactly the brute-force pairs with an end it owns",
                    held == expect && held.size() == pl.i.size()));
  bool ordered = true;
  for (size_t k = 1; k < pl.i.size(); k++) {
    const auto prev = std::make_pair(sim->particles->ghost.pid[pl.i[k - 1]], sim->particles->ghost.pid[pl.j[k - 1]]),
               cur  = std::make_pair(sim->particles->ghost.pid[pl.i[k]], sim->particles->ghost.pid[pl.j[k]]);
    if (!(prev < cur)) ordered = false;
  }
  PetscCall(Verdict("pair list in particle-id order", ordered));
  if (dom.periodic[1]) PetscCall(Verdict("pairs across the periodic edge present", periodic_pairs > 0));
  PetscCall(Verdict("pairs across ranks present when there are several", size == 1 || cross_pairs > 0));

  // Ghost values after an update: every ghost equals its owner, and is owned by another rank.
  {
    Field<Vec2> v;
    PetscCall(v.Get(sim->particles->swarm, field::v));
    for (PetscInt i = 0; i < n; i++)
      v[i] = {1.0 * (double)sim->particles->ghost.pid[i], -2.0 * (double)sim->particles->ghost.pid[i]};
    PetscCall(v.Restore());
    PetscCall(HaloUpdateField(sim->particles, field::v, sim->particles->ghost.v));
    bool same = true, foreign = true;
    for (PetscInt k = n; k < n + sim->particles->halo.ng; k++) {
      const PetscInt64 p = sim->particles->ghost.pid[k];
      if (sim->particles->ghost.v[k].x != 1.0 * (double)p || sim->particles->ghost.v[k].y != -2.0 * (double)p)
        same = false;
      if (owner[p] == rank) foreign = false;
      const PetscInt a = std::find(apid.begin(), apid.end(), p) - apid.begin();
      if (ax[a].x != sim->particles->ghost.x[k].x || ax[a].y != sim->particles->ghost.x[k].y ||
          ah[a] != sim->particles->ghost.h[k])
        same = false;
    }
    PetscCall(Verdict("ghosts carry their owners' values after a halo update", same));
    PetscCall(Verdict("ghosts come from other ranks only", foreign));
  }
  {
    PetscInt empty = n == 0 ? 1 : 0, gempty;
    PetscCallMPI(MPI_Allreduce(&empty, &gempty, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "ranks without particles: %" PetscInt_FMT "\n", gempty));
  }
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: periodic
    nsize: {{1 2 3}}
    args: -mcsph_case plate_impact -mcsph_dx 0.4e-3 -mcsph_plate_impact_flyer_length 4e-3 -mcsph_plate_impact_target_length 4e-3 -mcsph_plate_impact_rows 12 -malloc_dump
    output_file: output/test_halo_periodic.out
    filter: grep -v "left the domain"
  test:
    suffix: corner
    nsize: 4
    args: -mcsph_case plate_impact -mcsph_dx 0.4e-3 -mcsph_plate_impact_flyer_length 4e-3 -mcsph_plate_impact_target_length 4e-3 -mcsph_plate_impact_rows 12 -da_processors_x 2 -da_processors_y 2 -malloc_dump
    output_file: output/test_halo_periodic.out
    filter: grep -v "left the domain"
  test:
    suffix: row
    nsize: 4
    args: -mcsph_case plate_impact -mcsph_dx 0.4e-3 -mcsph_plate_impact_flyer_length 4e-3 -mcsph_plate_impact_target_length 4e-3 -mcsph_plate_impact_rows 12 -da_processors_x 4 -da_processors_y 1 -malloc_dump
    output_file: output/test_halo_periodic.out
    filter: grep -v "left the domain"
  test:
    suffix: empty_ranks
    nsize: 4
    args: -mcsph_case high_velocity -mcsph_dx 1.0e-3 -ts_max_time 2e-6 -da_processors_x 4 -da_processors_y 1 -scatter 0 -malloc_dump
TEST*/
