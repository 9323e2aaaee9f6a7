// -mcsph_scene_measure rubber_rings: the rubber rings' state after rebound (REFERENCE.md 4.2).
// A reduction over all ranks.
#include <algorithm>
#include <cmath>
#include <numeric>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/neighbours.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
namespace {
// Rubber rings (REFERENCE.md 4.2): fragments are the connected components of each body's interacting pairs
// (|x_ij| < 2 h_ij); intact rings are one component each, and rings_largest_fragment_rel says how much of the worse
// ring its largest component holds (1 - a few particles / N for a ring that shed a few particles). Rebound: each
// ring's centre-of-mass x-velocity over its
// initial value (negative once it has rebounded); separation: the smallest distance between particles of different
// bodies over the spacing.
struct RubberRingsMetrics final : Metrics {
  std::vector<PetscReal> vx0;
  PetscErrorCode         Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode         Save(StateList &) const override { return 0; } // measured at the end only
  PetscErrorCode         Load(MPI_Comm, const StateList &) override { return 0; }
  PetscErrorCode         Report(Sim sim, PetscReal, MetricList &out) override
  {
    PetscInt               n, nl;
    Field<Vec2>            xl, v;
    Field<PetscReal>       m, hl;
    Field<PetscInt>        bodyl;
    const PetscInt         nb = (PetscInt)sim->bodies.size();
    std::vector<PetscReal> mom(2 * nb);
    ExactSum               msum(2 * nb);
    PetscMPIInt            size;
    PetscFunctionBeginUser;
    // The fragment count needs the whole pair graph: every rank gathers the particles (once, at the end) and runs the
    // union-find over a pair list of all of them, in particle-id order, so the count is the same on any layout.
    PetscCallMPI(MPI_Comm_size(sim->comm, &size));
    PetscCall(ParticlesGetLocalSize(sim->particles, &nl));
    PetscCall(xl.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(m.Get(sim->particles->swarm, field::m));
    PetscCall(hl.Get(sim->particles->swarm, field::h));
    PetscCall(bodyl.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < nl; i++) {
      msum.Add(2 * bodyl[i], m[i] * v[i].x);
      msum.Add(2 * bodyl[i] + 1, m[i]);
    }
    std::vector<PetscReal> lrec(4 * nl), grec;
    {
      Field<PetscInt64> pid;
      PetscCall(pid.Get(sim->particles->swarm, field::pid));
      for (PetscInt i = 0; i < nl; i++) {
        lrec[4 * i]     = (PetscReal)pid[i];
        lrec[4 * i + 1] = xl[i].x;
        lrec[4 * i + 2] = xl[i].y;
        lrec[4 * i + 3] = hl[i];
      }
    }
    std::vector<PetscInt> lbody(bodyl.data, bodyl.data + nl), gbody;
    PetscCall(msum.Reduce(sim->comm, mom.data()));
    {
      std::vector<PetscMPIInt> cnt(size), dsp(size + 1, 0), cnt4(size), dsp4(size + 1, 0);
      PetscMPIInt              c = (PetscMPIInt)nl;
      PetscCallMPI(MPI_Allgather(&c, 1, MPI_INT, cnt.data(), 1, MPI_INT, sim->comm));
      for (PetscMPIInt r = 0; r < size; r++) {
        dsp[r + 1]  = dsp[r] + cnt[r];
        cnt4[r]     = 4 * cnt[r];
        dsp4[r + 1] = 4 * dsp[r + 1];
      }
      n = dsp[size];
      grec.resize(4 * n);
      gbody.resize(n);
      PetscCallMPI(
        MPI_Allgatherv(lrec.data(), 4 * c, MPIU_REAL, grec.data(), cnt4.data(), dsp4.data(), MPIU_REAL, sim->comm));
      PetscCallMPI(
        MPI_Allgatherv(lbody.data(), c, MPIU_INT, gbody.data(), cnt.data(), dsp.data(), MPIU_INT, sim->comm));
    }
    // In id order, so that the pair list and the union-find do not depend on the layout.
    std::vector<PetscInt> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](PetscInt a, PetscInt b) { return grec[4 * a] < grec[4 * b]; });
    std::vector<Vec2>       x(n);
    std::vector<PetscReal>  h(n);
    std::vector<PetscInt>   body(n);
    std::vector<PetscInt64> ids(n);
    for (PetscInt k = 0; k < n; k++) {
      const PetscInt a = order[k];
      ids[k]           = (PetscInt64)grec[4 * a];
      x[k]             = {grec[4 * a + 1], grec[4 * a + 2]};
      h[k]             = grec[4 * a + 3];
      body[k]          = gbody[a];
    }
    CellList cl;
    PairList pl;
    PetscCall(CellListBuild(sim->particles->domain, n, x.data(), cl));
    PetscCall(PairListBuild(sim->particles->domain, cl, n, x.data(), h.data(), sim->particles->pairs.skin, pl));
    PetscCall(PairListOrder(pl, n, ids.data()));
    std::vector<PetscInt> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](PetscInt a) {
      while (parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    PetscReal dmin = PETSC_MAX_REAL;
    for (size_t k = 0; k < pl.i.size(); k++) {
      const PetscInt  i = pl.i[k], j = pl.j[k];
      const PetscReal r = std::sqrt(Norm2(sim->particles->domain.Separation(x[i], x[j]))), hij = 0.5 * (h[i] + h[j]);
      if (body[i] != body[j]) dmin = std::min(dmin, r / (hij / sim->scheme.hdx));
      else if (r < 2.0 * hij) parent[find(i)] = find(j);
    }
    PetscInt              fragments = 0;
    std::vector<PetscInt> csize(n, 0), total(nb, 0), largest(nb, 0);
    for (PetscInt i = 0; i < n; i++) {
      if (find(i) == i) fragments++;
      csize[find(i)]++;
      total[body[i]]++;
    }
    for (PetscInt i = 0; i < n; i++)
      if (find(i) == i) largest[body[i]] = std::max(largest[body[i]], csize[i]);
    PetscReal share = 1.0; // the smallest, over the rings, of the largest fragment's share of the ring's particles
    for (PetscInt b = 0; b < nb; b++)
      if (total[b] > 0) share = std::min(share, (PetscReal)largest[b] / (PetscReal)total[b]);
    out.push_back({"rings_fragments", (PetscReal)fragments});
    out.push_back({"rings_intact", fragments == nb ? 1.0 : 0.0});
    out.push_back({"rings_largest_fragment_rel", share});
    for (PetscInt b = 0; b < nb && b < 2; b++)
      out.push_back({b ? "rings_com_vx_rel_1" : "rings_com_vx_rel_0", mom[2 * b] / mom[2 * b + 1] / vx0[b]});
    out.push_back({"rings_min_gap_rel", dmin == PETSC_MAX_REAL ? 99.0 : dmin}); // 99: no pair across bodies at all
    PetscFunctionReturn(0);
  }
};

} // namespace

PetscErrorCode MeasureCreate_RubberRings(Sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  auto *rm = new RubberRingsMetrics;
  for (const Body &b : sc.bodies) rm->vx0.push_back(b.v0.x != 0.0 ? b.v0.x : 1.0);
  *m = rm;
  PetscFunctionReturn(0);
}
} // namespace mcsph
