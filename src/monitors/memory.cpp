// -mcsph_view_memory: where the memory of a run is, by part, after the solve (docs/performance.md, "Memory"). Each
// part is the capacity of its arrays (what is allocated, not what is in use), summed over the ranks and divided by
// the particles; the resident set size of the process is printed beside, and what it holds beyond the parts (the
// cell DM, PETSc's and MPI's own memory, the libraries) is their difference.
#include <petscdmswarm.h>
#include <vector>
#include "mcsph/sim.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
namespace {
template <class T>
double Bytes(const std::vector<T> &v)
{
  return (double)v.capacity() * (double)sizeof(T);
}
template <class T, class... R>
double Bytes(const std::vector<T> &v, const R &...rest)
{
  return Bytes(v) + Bytes(rest...);
}

double PairGeometryBytes(const PairGeometry &g)
{
  return Bytes(g.i, g.j, g.gradW, g.gradWj, g.inv_h);
}

// The stages' scratch (sim.hpp Scratch): every per-particle and per-pair array of the step products and of each stage.
double ScratchBytes(const Scratch &s)
{
  const auto &st = s.step;
  double      b  = Bytes(st.xstart, st.rho_n, st.divv, st.Sr_n, st.pr, st.remedy_b, st.press_b, st.Binv, st.rate,
                         st.av_signal, st.av_phimax, st.hoop_dev, st.hoop_p, st.hoop_remedy);
  b += Bytes(s.deviatoric.acc, s.pressure_correction.acc, s.continuity.vol, s.continuity.rho_sum, s.energy.vbar,
             s.energy.dedt, s.density.vol, s.density.divv, s.density.vbar, s.jaumann.vol, s.jaumann.L);
  b += Bytes(s.art_stress.acc, s.art_stress.R, s.art_stress.dedt, s.plastic.eps_n, s.art_visc.acc, s.art_visc.cs,
             s.art_visc.heat);
  const auto &c = s.conv;
  b += Bytes(c.xstart, c.v_n, c.vpos, c.acc, c.rho_n, c.e_n, c.drho, c.dedt, c.vol, c.pr, c.cs, c.av_f, c.alpha_n,
             c.S_n, c.Sr_n, c.R, c.L, c.hoop, c.rho_sum, c.tension);
  b += Bytes(s.contact.slope, s.contact.dsxx, s.contact.dsxy, s.contact.dsyy, s.contact.B, s.contact.Z);
  return b;
}
} // namespace

PetscErrorCode SimViewMemory(Sim sim, PetscViewer viewer)
{
  const Particles P = sim->particles;
  PetscInt        n, N;
  PetscLogDouble  rss;

  PetscFunctionBeginUser;
  PetscCall(ParticlesGetLocalSize(P, &n));
  PetscCall(ParticlesGetSize(P, &N));
  double swarm = 0.0;
  for (const std::string &f : P->fields) {
    PetscInt      bs;
    PetscDataType type;
    size_t        size;
    void         *data;
    PetscCall(DMSwarmGetField(P->swarm, f.c_str(), &bs, &type, &data));
    PetscCall(DMSwarmRestoreField(P->swarm, f.c_str(), &bs, &type, &data));
    PetscCall(PetscDataTypeGetSize(type, &size));
    swarm += (double)n * (double)bs * (double)size;
  }
  const Ghosted &gh = P->ghost;
  const Halo    &ha = P->halo;
  PetscCall(PetscMemoryGetCurrentUsage(&rss));
  const char  *names[] = {"swarm fields (DMSwarm, in use)",
                          "halo copies of owned and ghost values",
                          "halo buffers",
                          "cell list",
                          "pair list",
                          "pair geometry on r(t)",
                          "pair geometry on r*, r(t + dt/2)",
                          "stage scratch"};
  const double ghost   = Bytes(gh.x, gh.x_star, gh.v, gh.v_prev, gh.v_star, gh.m, gh.h, gh.rho, gh.p, gh.e, gh.alpha,
                               gh.S, gh.body, gh.pid);
  double       part[]  = {swarm,
                          ghost,
                          Bytes(ha.buf, ha.send, ha.mirror_src, ha.sends_per_rank),
                          Bytes(P->cells.start, P->cells.order, P->cells.cell_of),
                          Bytes(P->pairs.i, P->pairs.j, P->pairs.x_build, P->pairs.h_build),
                          PairGeometryBytes(P->geom_n),
                          PairGeometryBytes(P->geom_star),
                          ScratchBytes(sim->scratch)};
  const int    np      = (int)(sizeof(part) / sizeof(part[0]));
  std::vector<double> local(part, part + np), sum(np + 1), max(np + 1);
  local.push_back((double)rss);
  PetscCallMPI(MPI_Allreduce(local.data(), sum.data(), np + 1, MPI_DOUBLE, MPI_SUM, sim->comm));
  PetscCallMPI(MPI_Allreduce(local.data(), max.data(), np + 1, MPI_DOUBLE, MPI_MAX, sim->comm));
  const double per   = N > 0 ? 1.0 / (double)N : 0.0;
  double       total = 0.0;
  PetscCall(PetscViewerASCIIPrintf(viewer,
                                   "mcsph memory at the end, %" PetscInt_FMT
                                   " particles: bytes per particle, MB on all "
                                   "ranks, MB on the largest rank\n",
                                   N));
  for (int k = 0; k < np; k++) {
    PetscCall(PetscViewerASCIIPrintf(viewer, "  %-36s %8.0f %10.1f %10.1f\n", names[k], sum[k] * per, sum[k] * 1e-6,
                                     max[k] * 1e-6));
    total += sum[k];
  }
  PetscCall(PetscViewerASCIIPrintf(viewer, "  %-36s %8.0f %10.1f\n", "the parts above", total * per, total * 1e-6));
  PetscCall(PetscViewerASCIIPrintf(viewer, "  %-36s %8.0f %10.1f %10.1f\n", "resident set size of the processes",
                                   sum[np] * per, sum[np] * 1e-6, max[np] * 1e-6));
  PetscFunctionReturn(0);
}
} // namespace mcsph
