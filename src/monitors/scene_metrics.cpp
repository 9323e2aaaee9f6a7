// Measurements of the shipped scenes (-mcsph_scene_measure; README "Scenes"): the oscillating plate's period against
// the thin-plate value, the rubber rings' state after rebound, the Sod tube's star state against the exact Riemann
// solution, and the resting block's stress against rho g depth. Every measurement is a reduction over all ranks.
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
// Oscillating plate (REFERENCE.md 4.1): the tip's mean transverse displacement d(t) starts at zero moving up, so its
// k-th zero crossing is at k T/2; T = 2 t_k / k from the last crossing. Thin-plate reference
// omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875, with E and nu from the material's K = rho0 c0^2 and mu.
struct OscillatingPlateMetrics final : Metrics {
  std::vector<char>      tip; // by particle id
  PetscReal              y0 = 0, d_prev = 0, t_prev = 0, amp = 0, T_ref = 0;
  std::vector<PetscReal> crossings;

  PetscErrorCode TipY(Sim sim, PetscReal *y)
  {
    PetscInt          n;
    PetscReal         glob[2];
    ExactSum          sum(2); // the same on any number of ranks (reduce.hpp)
    Field<Vec2>       x;
    Field<PetscInt64> pid;
    PetscFunctionBeginUser;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(pid.Get(sim->particles->swarm, field::pid));
    for (PetscInt i = 0; i < n; i++)
      if (tip[pid[i]]) {
        sum.Add(0, x[i].y);
        sum.Add(1, 1.0);
      }
    PetscCall(sum.Reduce(sim->comm, glob));
    *y = glob[0] / glob[1];
    PetscFunctionReturn(0);
  }
  PetscErrorCode Observe(Sim sim, PetscReal t) override
  {
    PetscReal y = 0.0;
    PetscFunctionBeginUser;
    PetscCall(TipY(sim, &y));
    const PetscReal d = y - y0;
    if (t_prev > 0.0 && ((d_prev > 0.0 && d <= 0.0) || (d_prev < 0.0 && d >= 0.0))) crossings.push_back(t_prev + (t - t_prev) * d_prev / (d_prev - d));
    amp    = std::max(amp, std::abs(d));
    d_prev = d;
    t_prev = t;
    PetscFunctionReturn(0);
  }
  PetscErrorCode Report(Sim, PetscReal, MetricList &out) override
  {
    PetscFunctionBeginUser;
    const PetscReal T = crossings.empty() ? NAN : 2.0 * crossings.back() / (PetscReal)crossings.size();
    out.push_back({"plate_half_periods", (PetscReal)crossings.size()});
    out.push_back({"plate_period_s", T});
    out.push_back({"plate_period_thin_plate_s", T_ref});
    out.push_back({"plate_period_error_rel", T / T_ref - 1.0});
    out.push_back({"plate_tip_amplitude_m", amp});
    PetscFunctionReturn(0);
  }
  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({
      "plate_tip", {d_prev, t_prev, amp}
    });
    out.push_back({"plate_crossings", crossings});
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    PetscFunctionBeginUser;
    PetscCall(StateGetScalars(comm, in, "plate_tip", {&d_prev, &t_prev, &amp}));
    PetscCall(StateGet(comm, in, "plate_crossings", -1, crossings));
    PetscFunctionReturn(0);
  }
};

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
      PetscCallMPI(MPI_Allgatherv(lrec.data(), 4 * c, MPIU_REAL, grec.data(), cnt4.data(), dsp4.data(), MPIU_REAL, sim->comm));
      PetscCallMPI(MPI_Allgatherv(lbody.data(), c, MPIU_INT, gbody.data(), cnt.data(), dsp.data(), MPIU_INT, sim->comm));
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
    for (PetscInt b = 0; b < nb && b < 2; b++) out.push_back({b ? "rings_com_vx_rel_1" : "rings_com_vx_rel_0", mom[2 * b] / mom[2 * b + 1] / vx0[b]});
    out.push_back({"rings_min_gap_rel", dmin == PETSC_MAX_REAL ? 99.0 : dmin}); // 99: no pair across bodies at all
    PetscFunctionReturn(0);
  }
};

// Exact Riemann problem of an ideal gas (Toro, Riemann Solvers, 3rd ed., section 4.3): p* by Newton on
// f_L(p) + f_R(p) + (u_R - u_L) = 0, then u*.
struct RiemannState {
  PetscReal rho, u, p;
};
static void ExactStar(const RiemannState &L, const RiemannState &R, PetscReal g, PetscReal *ps, PetscReal *us)
{
  auto f = [g](const RiemannState &K, PetscReal p, PetscReal *df) {
    const PetscReal c = std::sqrt(g * K.p / K.rho);
    if (p > K.p) { // shock
      const PetscReal A = 2.0 / ((g + 1.0) * K.rho), B = (g - 1.0) / (g + 1.0) * K.p, q = std::sqrt(A / (p + B));
      *df = q * (1.0 - 0.5 * (p - K.p) / (p + B));
      return (p - K.p) * q;
    }
    *df = 1.0 / (K.rho * c) * std::pow(p / K.p, -(g + 1.0) / (2.0 * g)); // rarefaction
    return 2.0 * c / (g - 1.0) * (std::pow(p / K.p, (g - 1.0) / (2.0 * g)) - 1.0);
  };
  PetscReal p = 0.5 * (L.p + R.p), dl, dr;
  for (int it = 0; it < 100; it++) {
    const PetscReal F = f(L, p, &dl) + f(R, p, &dr) + R.u - L.u, pn = std::max(1e-12 * p, p - F / (dl + dr));
    const bool      done = std::abs(pn - p) < 1e-14 * (pn + p);
    p                    = pn;
    if (done) break;
  }
  *ps = p;
  *us = 0.5 * (L.u + R.u) + 0.5 * (f(R, p, &dr) - f(L, p, &dl));
}

// Sod tube (REFERENCE.md 4.3): bodies 0 (left) and 1 (right) of an ideal gas, held walls beyond. At the end, bin
// means of p and v_x (bins two spacings wide) over the star region between the rarefaction tail and the shock,
// leaving out three smoothing lengths at each wave and around the contact: the star pressure and velocity are their
// means, the post-shock oscillation the largest bin deviation of p from the exact p*.
struct SodMetrics final : Metrics {
  RiemannState   Ls{}, Rs{};
  PetscReal      g = 1.4, x0 = 0, dx = 0, h = 0;
  PetscErrorCode Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode Save(StateList &) const override { return 0; } // measured at the end only
  PetscErrorCode Load(MPI_Comm, const StateList &) override { return 0; }
  PetscErrorCode Report(Sim sim, PetscReal t, MetricList &out) override
  {
    PetscReal ps, us;
    PetscFunctionBeginUser;
    ExactStar(Ls, Rs, g, &ps, &us);
    const PetscReal        cl = std::sqrt(g * Ls.p / Ls.rho), csl = cl * std::pow(ps / Ls.p, (g - 1.0) / (2.0 * g));
    const PetscReal        cr = std::sqrt(g * Rs.p / Rs.rho), S = Rs.u + cr * std::sqrt((g + 1.0) / (2.0 * g) * ps / Rs.p + (g - 1.0) / (2.0 * g));
    const PetscReal        a = x0 + (us - csl) * t + 3.0 * h, b = x0 + S * t - 3.0 * h, xc = x0 + us * t;
    const PetscReal        w    = 2.0 * dx;
    const PetscInt         nbin = std::max((PetscInt)1, (PetscInt)std::ceil((b - a) / w));
    std::vector<PetscReal> glob(3 * nbin);
    ExactSum               bins(3 * nbin); // the same on any number of ranks (reduce.hpp)
    PetscInt               n;
    Field<Vec2>            x, v;
    Field<PetscReal>       p;
    Field<PetscInt>        body;
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(v.Get(sim->particles->swarm, field::v));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      if (body[i] > 1 || x[i].x < a || x[i].x >= b || std::abs(x[i].x - xc) < 3.0 * h) continue;
      const PetscInt k = std::min(nbin - 1, (PetscInt)((x[i].x - a) / w));
      bins.Add(3 * k, p[i]);
      bins.Add(3 * k + 1, v[i].x);
      bins.Add(3 * k + 2, 1.0);
    }
    PetscCall(bins.Reduce(sim->comm, glob.data()));
    PetscReal sp = 0, su = 0, cnt = 0, osc = 0;
    for (PetscInt k = 0; k < nbin; k++) {
      if (glob[3 * k + 2] == 0) continue;
      sp += glob[3 * k];
      su += glob[3 * k + 1];
      cnt += glob[3 * k + 2];
      osc = std::max(osc, std::abs(glob[3 * k] / glob[3 * k + 2] - ps) / ps);
    }
    out.push_back({"sod_p_star", cnt > 0 ? sp / cnt : NAN});
    out.push_back({"sod_p_star_exact", ps});
    out.push_back({"sod_p_star_error_rel", cnt > 0 ? sp / cnt / ps - 1.0 : NAN});
    out.push_back({"sod_u_star", cnt > 0 ? su / cnt : NAN});
    out.push_back({"sod_u_star_exact", us});
    out.push_back({"sod_u_star_error_rel", cnt > 0 ? su / cnt / us - 1.0 : NAN});
    out.push_back({"sod_oscillation_rel", cnt > 0 ? osc : NAN});
    PetscFunctionReturn(0);
  }
};

// Resting block (body 0) on held ground under gravity g = (0, -g): the body-force step starts the block oscillating
// about its static state (nothing damps it), so sigma_yy is averaged over the second half of the run in depth bins two
// spacings wide and compared with the static -rho0 g depth; bins within three smoothing lengths of the top and bottom
// are left out. The error is the largest bin deviation over rho0 g H.
struct RestingBlockMetrics final : Metrics {
  PetscReal              top = 0, H = 0, rho0 = 0, g = 0, dx = 0, h = 0, t_from = 0;
  PetscInt               nbin = 0, samples = 0;
  std::vector<PetscReal> sum; // per bin: time sum of the bin mean of sigma_yy
  PetscErrorCode         Observe(Sim sim, PetscReal t) override
  {
    PetscInt               n;
    Field<Vec2>            x;
    Field<PetscReal>       p;
    Field<Stress>          S;
    Field<PetscInt>        body;
    std::vector<PetscReal> glob(2 * nbin);
    ExactSum               bins(2 * nbin); // the same on any number of ranks (reduce.hpp)
    PetscFunctionBeginUser;
    if (t < t_from) PetscFunctionReturn(0);
    PetscCall(ParticlesGetLocalSize(sim->particles, &n));
    PetscCall(x.Get(sim->particles->swarm, field::x));
    PetscCall(p.Get(sim->particles->swarm, field::p));
    PetscCall(S.GetOptional(sim->particles->swarm, field::S, sim->pipeline.has_S));
    PetscCall(body.Get(sim->particles->swarm, field::body));
    for (PetscInt i = 0; i < n; i++) {
      const PetscInt k = (PetscInt)std::floor((top - x[i].y) / (2.0 * dx));
      if (body[i] != 0 || k < 0 || k >= nbin) continue;
      bins.Add(2 * k, S.Value(i).yy - p[i]);
      bins.Add(2 * k + 1, 1.0);
    }
    PetscCall(bins.Reduce(sim->comm, glob.data()));
    for (PetscInt k = 0; k < nbin; k++)
      if (glob[2 * k + 1] > 0) sum[k] += glob[2 * k] / glob[2 * k + 1];
    samples++;
    PetscFunctionReturn(0);
  }
  PetscErrorCode Report(Sim, PetscReal, MetricList &out) override
  {
    PetscReal err = 0, mid = NAN;
    PetscFunctionBeginUser;
    for (PetscInt k = 0; k < nbin; k++) {
      const PetscReal d = (k + 0.5) * 2.0 * dx;
      if (d < 3.0 * h || d > H - 3.0 * h || !samples) continue;
      const PetscReal s = sum[k] / samples, ref = -rho0 * g * d;
      err = std::max(err, std::abs(s - ref) / (rho0 * g * H));
      if (k == nbin / 2) mid = s / ref;
    }
    out.push_back({"block_sigma_yy_error_rel", samples ? err : NAN});
    out.push_back({"block_sigma_yy_mid_ratio", mid});
    out.push_back({"block_samples", (PetscReal)samples});
    PetscFunctionReturn(0);
  }
  PetscErrorCode Save(StateList &out) const override
  {
    out.push_back({"block_samples", {(PetscReal)samples}});
    out.push_back({"block_sum", sum});
    return 0;
  }
  PetscErrorCode Load(MPI_Comm comm, const StateList &in) override
  {
    std::vector<PetscReal> a;
    PetscFunctionBeginUser;
    PetscCall(StateGet(comm, in, "block_samples", 1, a));
    samples = (PetscInt)a[0];
    PetscCall(StateGet(comm, in, "block_sum", nbin, sum));
    PetscFunctionReturn(0);
  }
};
} // namespace

PetscErrorCode SceneMetricsCreate(Sim sim, const Scene &sc, Metrics **m)
{
  const PetscInt N = sim->N0;
  PetscFunctionBeginUser;
  *m = nullptr;
  if (sc.measure == "oscillating_plate") {
    auto                *om   = new OscillatingPlateMetrics;
    const BodyParticles &bp   = sc.particles[0];
    const Material      &mt   = sc.bodies[0].material;
    PetscReal            ymin = PETSC_MAX_REAL, ymax = PETSC_MIN_REAL, xmax = PETSC_MIN_REAL, ys = 0, cnt = 0;
    for (const Vec2 &p : bp.x) {
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
      xmax = std::max(xmax, p.x);
    }
    om->tip.assign(N, 0);
    for (size_t k = 0; k < bp.x.size(); k++)
      if (bp.x[k].x > xmax - 0.5 * sc.bodies[0].dx) { // body 0's ids come first
        om->tip[k] = 1;
        ys += bp.x[k].y;
        cnt += 1;
      }
    om->y0            = ys / cnt;
    const PetscReal K = mt.rho0() * mt.eos.mg.c0 * mt.eos.mg.c0, mu = mt.mu;
    const PetscReal E = 9.0 * K * mu / (3.0 * K + mu), nu = (3.0 * K - 2.0 * mu) / (2.0 * (3.0 * K + mu));
    const PetscReal Hp = ymax - ymin + sc.bodies[0].dx, k = 1.875 / sc.cantilever_length;
    const PetscReal omega = std::sqrt(E * Hp * Hp * k * k * k * k / (12.0 * mt.rho0() * (1.0 - nu * nu)));
    PetscCheck(sc.cantilever_length > 0, sim->comm, PETSC_ERR_ARG_WRONG, "-mcsph_scene_measure oscillating_plate needs body 0 with -mcsph_<body>_velocity_profile cantilever");
    om->T_ref = 2.0 * PETSC_PI / omega;
    *m        = om;
  } else if (sc.measure == "rubber_rings") {
    auto *rm = new RubberRingsMetrics;
    for (const Body &b : sc.bodies) rm->vx0.push_back(b.v0.x != 0.0 ? b.v0.x : 1.0);
    *m = rm;
  } else if (sc.measure == "sod") {
    PetscCheck(sc.bodies.size() >= 2 && sc.bodies[0].material.eos.type == eos::Type::IdealGas && sc.bodies[1].material.eos.type == eos::Type::IdealGas, sim->comm, PETSC_ERR_ARG_WRONG, "-mcsph_scene_measure sod needs bodies 0 (left) and 1 (right) of ideal gas");
    auto           *sm = new SodMetrics;
    const Material &ml = sc.bodies[0].material, &mr = sc.bodies[1].material;
    sm->g        = ml.eos.gas_gamma;
    sm->Ls       = {ml.rho0(), 0.0, eos::Pressure(ml.eos, ml.rho0(), sc.bodies[0].e_init)};
    sm->Rs       = {mr.rho0(), 0.0, eos::Pressure(mr.eos, mr.rho0(), sc.bodies[1].e_init)};
    sm->dx       = std::max(sc.bodies[0].dx, sc.bodies[1].dx);
    sm->h        = sim->scheme.hdx * sm->dx;
    PetscReal xr = PETSC_MAX_REAL;
    for (const Vec2 &p : sc.particles[1].x) xr = std::min(xr, p.x);
    sm->x0 = xr - 0.5 * sc.bodies[1].dx;
    *m     = sm;
  } else if (sc.measure == "resting_block") {
    PetscCheck(sim->scheme.g.y < 0.0 && sim->scheme.g.x == 0.0, sim->comm, PETSC_ERR_ARG_WRONG, "-mcsph_scene_measure resting_block needs gravity along -y (-mcsph_gravity 0,-g)");
    auto     *bm   = new RestingBlockMetrics;
    PetscReal ymin = PETSC_MAX_REAL, ymax = PETSC_MIN_REAL;
    for (const Vec2 &p : sc.particles[0].x) {
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
    }
    bm->dx     = sc.bodies[0].dx;
    bm->h      = sim->scheme.hdx * bm->dx;
    bm->top    = ymax + 0.5 * bm->dx;
    bm->H      = ymax - ymin + bm->dx;
    bm->rho0   = sc.bodies[0].material.rho0();
    bm->g      = -sim->scheme.g.y;
    bm->nbin   = (PetscInt)std::ceil(bm->H / (2.0 * bm->dx));
    bm->t_from = 0.5 * sc.t_end;
    bm->sum.assign(bm->nbin, 0.0);
    *m = bm;
  } else PetscCheck(sc.measure.empty() || sc.measure == "none", sim->comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown -mcsph_scene_measure '%s'; valid: none, oscillating_plate, rubber_rings, sod, resting_block", sc.measure.c_str());
  PetscFunctionReturn(0);
}
} // namespace mcsph
