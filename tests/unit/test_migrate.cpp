// Checks migration of the particle swarm over the DMDA cell DM: after scattering every particle to a random place
// inside the domain and migrating, every particle id is present exactly once on some rank (DMSwarmMigrate deletes
// particles it cannot place, so a bug here loses material silently); a particle pushed outside the domain is
// counted, reported and removed with its mass and momentum kept in the conservation books. Run on 1 and 2 ranks with
// the same expected output.
#include <algorithm>
#include <random>
#include <vector>
#include <petscsys.h>
#include "mcsph/sim.hpp"
#include "mcsph/swarm.hpp"

using namespace mcsph;

static void Verdict(const char *what, bool ok)
{
  PetscPrintf(PETSC_COMM_WORLD, "%s: %s\n", what, ok ? "yes" : "no");
}

int main(int argc, char **argv)
{
  Sim         sim;
  PetscMPIInt rank, size;
  PetscBool   reordered;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscOptionsSetValue(NULL, "-mcsph_case", "low_velocity"));
  PetscCall(PetscOptionsSetValue(NULL, "-mcsph_dx", "1.0e-3"));
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(SimSetFromOptions(sim));
  PetscCall(SimSetUp(sim));
  PetscInt N;
  PetscCall(ParticlesGetSize(sim->particles, &N));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "particles after set-up: %" PetscInt_FMT "\n", N));
  Totals t0;
  PetscCall(SimComputeTotals(sim, &t0));
  {
    std::mt19937                           gen(11 + rank);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    PetscInt                               n;
    Field<Vec2>                            x;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    for (PetscInt i = 0; i < n; i++)
      x[i] = {sim->particles->domain.lo[0] + U(gen) * sim->particles->domain.Length(0),
              sim->particles->domain.lo[1] + U(gen) * sim->particles->domain.Length(1)};
  }
  PetscCall(ParticlesMigrate(sim->particles, &reordered));
  {
    PetscInt          n, ng;
    Field<PetscInt64> pid;
    std::vector<int>  seen(N, 0), all(N, 0);
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++) seen[pid[i]]++;
    PetscCall(pid.Restore());
    PetscCallMPI(MPI_Allreduce(seen.data(), all.data(), (int)N, MPI_INT, MPI_SUM, PETSC_COMM_WORLD));
    PetscCall(ParticlesGetSize(sim->particles, &ng));
    Verdict("every particle id present exactly once after scattering and migration",
            ng == N && std::all_of(all.begin(), all.end(), [](int c) { return c == 1; }));
    PetscInt nlocal_ok = 1, all_ok;
    {
      Field<Vec2> x;
      PetscCall(x.Get(sim->particles->swarm, field::x));
      for (PetscInt i = 0; i < n; i++)
        if (!sim->particles->domain.Contains(x[i])) nlocal_ok = 0;
    }
    PetscCallMPI(MPI_Allreduce(&nlocal_ok, &all_ok, 1, MPIU_INT, MPI_MIN, PETSC_COMM_WORLD));
    Verdict("every particle inside the domain", all_ok == 1);
  }
  {
    // Push one particle (on the last rank holding any) out of the domain.
    PetscInt    n, mine, owner;
    Field<Vec2> x;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    mine = n > 0 ? rank : -1;
    PetscCallMPI(MPI_Allreduce(&mine, &owner, 1, MPIU_INT, MPI_MAX, PETSC_COMM_WORLD));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    if (rank == owner) x[0].x = sim->particles->domain.hi[0] + 1.0;
    PetscCall(x.Restore());
    PetscCall(ParticlesMigrate(sim->particles, &reordered));
    PetscInt ng;
    PetscCall(ParticlesGetSize(sim->particles, &ng));
    Totals t1;
    PetscCall(SimComputeTotals(sim, &t1));
    Verdict("escaped particle counted once", sim->particles->escaped == 1 && ng == N - 1);
    Verdict("mass and momentum of the escaped particle kept in the books",
            std::abs(t1.mass - t0.mass) < 1e-12 * t0.mass && std::abs(t1.px - t0.px) < 1e-12 * std::abs(t0.px));
  }
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}

/*TEST
  test:
    suffix: 0
    nsize: {{1 2}}
    args: -malloc_dump
    output_file: output/test_migrate_0.out
    filter: grep -v "left the domain"
TEST*/
