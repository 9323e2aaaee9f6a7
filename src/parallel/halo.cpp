// Particle halo over PetscSF (see halo.hpp).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <petscdmda.h>
#include "mcsph/halo.hpp"
#include "mcsph/log.hpp"
#include "mcsph/particles.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
static_assert(sizeof(Vec2) == 2 * sizeof(PetscReal) && sizeof(Stress) == 4 * sizeof(PetscReal), "packed as reals");
PetscErrorCode HaloSetUp(_p_Particles *P, PetscReal reach)
{
  Halo           &halo = P->halo;
  const Domain   &dom  = P->domain;
  const PetscInt *lv[2];
  PetscInt        m, n;

  PetscFunctionBeginUser;
  halo.reach = reach;
  PetscCallMPI(MPI_Comm_rank(P->comm, &halo.rank));
  PetscCallMPI(MPI_Comm_size(P->comm, &halo.size));
  PetscCall(DMDAGetInfo(P->celldm, NULL, NULL, NULL, NULL, &m, &n, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCall(DMDAGetOwnershipRanges(P->celldm, &lv[0], &lv[1], NULL));
  halo.nproc[0] = m;
  halo.nproc[1] = n;
  // The cell DM has nelem + 1 vertices per direction, each element P->cells_per_element neighbour cells. A process
  // column owning vertices [vs, ve) places the particles of elements [vs - 1, ve - 1) (elements [0, ve - 1) for the
  // first), as DMDA's point location does: neighbour cells [c (vs - 1), c (ve - 1)), the last ending at ncell.
  for (int d = 0; d < 2; d++) {
    const PetscInt c  = P->cells_per_element[d];
    PetscInt       vs = 0;
    halo.estart[d].assign(halo.nproc[d] + 1, 0);
    for (PetscInt k = 0; k < halo.nproc[d]; k++) {
      halo.estart[d][k] = k == 0 ? 0 : std::min(c * (vs - 1), dom.ncell[d]);
      vs += lv[d][k];
    }
    halo.estart[d][halo.nproc[d]] = dom.ncell[d];
    for (PetscInt k = 0; k < halo.nproc[d]; k++) {
      const PetscInt cells = halo.estart[d][k + 1] - halo.estart[d][k];
      PetscCheck(cells >= 1, P->comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "Rank region thinner than one kernel support: process %s %" PetscInt_FMT " of %" PetscInt_FMT
                 " owns %" PetscInt_FMT " of the %" PetscInt_FMT
                 " neighbour cells (each %g m, one kernel support plus skin) in %s; use fewer ranks in that direction "
                 "(-da_processors_%s)",
                 d ? "row" : "column", k, halo.nproc[d], cells, dom.ncell[d], (double)dom.cell[d], d ? "y" : "x",
                 d ? "y" : "x");
    }
    PetscCheck(dom.cell[d] >= reach * (1.0 - 1e-12), P->comm, PETSC_ERR_PLIB,
               "Neighbour cell %g m narrower than the halo reach %g m", (double)dom.cell[d], (double)reach);
  }
  halo.regions.resize(halo.size);
  for (PetscInt py = 0; py < halo.nproc[1]; py++)
    for (PetscInt px = 0; px < halo.nproc[0]; px++) {
      RankRegion &r = halo.regions[px + py * halo.nproc[0]];
      r.lo[0]       = dom.lo[0] + halo.estart[0][px] * dom.cell[0];
      r.hi[0]       = dom.lo[0] + halo.estart[0][px + 1] * dom.cell[0];
      r.lo[1]       = dom.lo[1] + halo.estart[1][py] * dom.cell[1];
      r.hi[1]       = dom.lo[1] + halo.estart[1][py + 1] * dom.cell[1];
    }
  if (halo.vec2 == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous(2, MPIU_REAL, &halo.vec2));
    PetscCallMPI(MPI_Type_commit(&halo.vec2));
    PetscCallMPI(MPI_Type_contiguous(4, MPIU_REAL, &halo.stress));
    PetscCallMPI(MPI_Type_commit(&halo.stress));
  }
  PetscFunctionReturn(0);
}

PetscMPIInt HaloOwnerOf(const _p_Particles *P, Vec2 x)
{
  const Halo   &halo = P->halo;
  const Domain &dom  = P->domain;
  PetscInt      p[2];
  for (int d = 0; d < 2; d++) {
    const PetscReal c = d ? x.y : x.x;
    PetscInt        e = (PetscInt)std::floor((c - dom.lo[d]) / dom.cell[d]);
    e                 = std::min(std::max(e, (PetscInt)0), dom.ncell[d] - 1);
    p[d] = (PetscInt)(std::upper_bound(halo.estart[d].begin(), halo.estart[d].end() - 1, e) - halo.estart[d].begin()) -
      1;
  }
  return (PetscMPIInt)(p[0] + p[1] * halo.nproc[0]);
}

// Distance from x to a rectangle along one direction, the nearest periodic image in a periodic one.
static inline PetscReal AxisGap(const Domain &dom, int d, PetscReal c, const RankRegion &r)
{
  PetscReal g = std::max({r.lo[d] - c, (PetscReal)0.0, c - r.hi[d]});
  if (dom.periodic[d]) {
    const PetscReal L = dom.Length(d);
    for (PetscReal s : {-L, L}) g = std::min(g, std::max({r.lo[d] - (c + s), (PetscReal)0.0, (c + s) - r.hi[d]}));
  }
  return g;
}

PetscErrorCode HaloBuild(_p_Particles *P, const Vec2 *xbuild)
{
  Halo           &halo = P->halo;
  const Domain   &dom  = P->domain;
  const PetscReal r2   = halo.reach * halo.reach * (1.0 + 1e-9); // slack for the region edges' round-off
  PetscInt        n;
  std::vector<std::vector<PetscInt>> sends(halo.size);
  std::vector<PetscMPIInt> scount(halo.size), rcount(halo.size), sdispl(halo.size + 1, 0), rdispl(halo.size + 1, 0);
  std::vector<PetscInt>    sbuf, rbuf;
  Field<Vec2>              x;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_HaloBuild, 0, 0, 0, 0));
  PetscCall(ParticlesGetLocalSize(P, &n));
  PetscCall(x.Get(P->swarm, field::x));
  {
    const RankRegion &own = halo.regions[halo.rank];
    const Vec2       *xp  = xbuild ? xbuild : x.data;
    for (PetscInt i = 0; i < n && halo.size > 1; i++) {
      const PetscReal c[2] = {xp[i].x, xp[i].y};
      // Every other region is at least as far as the nearest edge of this one (the regions tile the domain).
      PetscReal       edge = PETSC_MAX_REAL;
      for (int d = 0; d < 2; d++) {
        const bool whole = halo.nproc[d] == 1; // no other rank across this direction, periodic or not
        if (!whole) edge = std::min({edge, c[d] - own.lo[d], own.hi[d] - c[d]});
      }
      if (edge * edge >= r2) continue;
      for (PetscMPIInt q = 0; q < halo.size; q++) {
        if (q == halo.rank) continue;
        const PetscReal gx = AxisGap(dom, 0, c[0], halo.regions[q]), gy = AxisGap(dom, 1, c[1], halo.regions[q]);
        if (gx * gx + gy * gy < r2) sends[q].push_back(i);
      }
    }
  }
  PetscCall(x.Restore());
  halo.sends_per_rank.assign(halo.size, 0);
  for (PetscMPIInt q = 0; q < halo.size; q++) {
    scount[q]              = (PetscMPIInt)sends[q].size();
    sdispl[q + 1]          = sdispl[q] + scount[q];
    halo.sends_per_rank[q] = scount[q];
  }
  PetscCallMPI(MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, P->comm));
  for (PetscMPIInt q = 0; q < halo.size; q++) rdispl[q + 1] = rdispl[q] + rcount[q];
  sbuf.resize(sdispl[halo.size]);
  rbuf.resize(rdispl[halo.size]);
  for (PetscMPIInt q = 0; q < halo.size; q++) std::copy(sends[q].begin(), sends[q].end(), sbuf.begin() + sdispl[q]);
  PetscCallMPI(MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPIU_INT, rbuf.data(), rcount.data(),
                             rdispl.data(), MPIU_INT, P->comm));

  // The SF's roots are the send list (sbuf: a particle sent to two ranks is two roots), packed before each update;
  // its leaves the ghost slots, in order of source rank, then of the source's particle index. Ghost k from rank q
  // is root first[q] + (k - rdispl[q]) of q, first[q] being where q's sends to this rank start in its list.
  std::vector<PetscMPIInt> first(halo.size);
  PetscCallMPI(MPI_Alltoall(sdispl.data(), 1, MPI_INT, first.data(), 1, MPI_INT, P->comm));
  const PetscInt           ng = rdispl[halo.size];
  std::vector<PetscSFNode> remote(ng);
  for (PetscMPIInt q = 0; q < halo.size; q++)
    for (PetscMPIInt k = rdispl[q]; k < rdispl[q + 1]; k++) {
      remote[k].rank  = q;
      remote[k].index = first[q] + (k - rdispl[q]);
    }
  halo.send.assign(sbuf.begin(), sbuf.end());
  PetscCall(PetscSFDestroy(&halo.sf));
  PetscCall(PetscSFCreate(P->comm, &halo.sf));
  PetscCall(PetscSFSetGraph(halo.sf, (PetscInt)halo.send.size(), ng, NULL, PETSC_COPY_VALUES, remote.data(),
                            PETSC_COPY_VALUES));
  PetscCall(PetscSFSetUp(halo.sf));
  halo.n   = n;
  halo.ng  = ng;
  halo.nsf = ng;
  halo.mirror_src.clear();
  PetscCall(PetscInfo(NULL,
                      "mcsph halo: rank %d owns %" PetscInt_FMT " particles, holds %" PetscInt_FMT
                      " ghosts, sends %" PetscInt_FMT " ghost copies\n",
                      (int)halo.rank, n, ng, (PetscInt)sdispl[halo.size]));

  Ghosted &g = P->ghost;
  if (xbuild) {
    g.x.assign(xbuild, xbuild + n);
    g.x.resize(n + ng);
    PetscCall(HaloUpdateArray(halo, g.x));
  } else PetscCall(HaloUpdateField(P, field::x, g.x));
  if (halo.mirror) {
    // Images of the owned and ghost particles within reach of the axis, in extended-index order.
    for (PetscInt k = 0; k < n + ng; k++)
      if (g.x[k].x * g.x[k].x < r2) halo.mirror_src.push_back(k);
    halo.ng = ng + (PetscInt)halo.mirror_src.size();
    g.x.resize(n + halo.ng);
    for (size_t k = 0; k < halo.mirror_src.size(); k++)
      g.x[n + ng + k] = {-g.x[halo.mirror_src[k]].x, g.x[halo.mirror_src[k]].y};
  }
  PetscCall(HaloUpdateField(P, field::m, g.m));
  PetscCall(HaloUpdateField(P, field::h, g.h));
  PetscCall(HaloUpdateField(P, field::body, g.body));
  PetscCall(HaloUpdateField(P, field::pid, g.pid));
  for (size_t k = 0; k < halo.mirror_src.size(); k++) g.pid[n + ng + k] = -(g.pid[halo.mirror_src[k]] + 1);
  PetscCall(PetscLogEventEnd(MCSPH_HaloBuild, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode HaloDestroy(Halo *halo)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSFDestroy(&halo->sf));
  if (halo->vec2 != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&halo->vec2));
  if (halo->stress != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&halo->stress));
  for (auto &p : halo->packed) PetscCallMPI(MPI_Type_free(&p.second));
  halo->packed.clear();
  PetscFunctionReturn(0);
}

// The mirror images of ext from their sources (HaloBcast).
static void MirrorFill(const Halo &halo, size_t itemsize, char *base, const PetscReal *signs)
{
  const size_t first = (size_t)(halo.n + halo.nsf);
  for (size_t k = 0; k < halo.mirror_src.size(); k++) {
    char *dst = base + (first + k) * itemsize;
    std::memcpy(dst, base + (size_t)halo.mirror_src[k] * itemsize, itemsize);
    if (signs) {
      PetscReal *r = reinterpret_cast<PetscReal *>(dst);
      for (size_t c = 0; c < itemsize / sizeof(PetscReal); c++) r[c] *= signs[c];
    }
  }
}

// The SF exchange of packed items: root holds the send list's items (halo.send), leaf receives the ghosts'.
static PetscErrorCode HaloExchange(const Halo &halo, MPI_Datatype unit, const void *root, void *leaf)
{
  PetscFunctionBeginUser;
  PetscCheck(halo.sf, PETSC_COMM_SELF, PETSC_ERR_ORDER, "HaloBuild() must come before a halo update");
  PetscCall(PetscLogEventBegin(MCSPH_HaloUpdate, 0, 0, 0, 0));
  PetscCall(PetscSFBcastBegin(halo.sf, unit, root, leaf, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(halo.sf, unit, root, leaf, MPI_REPLACE));
  PetscCall(PetscLogEventEnd(MCSPH_HaloUpdate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode HaloBcast(const Halo &halo, MPI_Datatype unit, size_t itemsize, void *ext, const PetscReal *signs)
{
  char *base = (char *)ext;

  PetscFunctionBeginUser;
  halo.buf.resize((halo.send.size() * itemsize + sizeof(PetscReal) - 1) / sizeof(PetscReal));
  char *root = reinterpret_cast<char *>(halo.buf.data());
  for (size_t s = 0; s < halo.send.size(); s++)
    std::memcpy(root + s * itemsize, base + (size_t)halo.send[s] * itemsize, itemsize);
  PetscCall(HaloExchange(halo, unit, root, base + halo.n * itemsize));
  MirrorFill(halo, itemsize, base, signs);
  PetscFunctionReturn(0);
}

template <class T>
static PetscErrorCode UpdateField(_p_Particles *P, const char fname[], std::vector<T> &ext)
{
  Field<T> f;
  PetscFunctionBeginUser;
  ext.resize(P->halo.n + P->halo.ng);
  PetscCall(f.Get(P->swarm, fname));
  std::copy(f.data, f.data + P->halo.n, ext.begin());
  PetscCall(HaloUpdateArray(P->halo, ext));
  PetscFunctionReturn(0);
}

// The extended array of a halo item, sized for nx owned and ghost particles, as reals.
static PetscReal *ItemArray(const HaloItem &it, PetscInt nx)
{
  if (it.ext_real) {
    it.ext_real->resize(nx);
    return it.ext_real->data();
  }
  if (it.ext_vec2) {
    it.ext_vec2->resize(nx);
    return reinterpret_cast<PetscReal *>(it.ext_vec2->data()); // Vec2 is two contiguous reals
  }
  it.ext_stress->resize(nx);
  return reinterpret_cast<PetscReal *>(it.ext_stress->data()); // Stress is four
}

PetscErrorCode HaloUpdateFields(_p_Particles *P, const HaloItem *items, size_t nitems)
{
  struct {
    const HaloItem *b, *e;
    const HaloItem *begin() const { return b; }
    const HaloItem *end() const { return e; }
  } range{items, items + nitems};
  Halo          &halo = P->halo;
  const PetscInt n = halo.n, nx = halo.n + halo.ng;
  PetscInt       w = 0, off = 0;
  MPI_Datatype   unit = MPI_DATATYPE_NULL;

  PetscFunctionBeginUser;
  for (const HaloItem &it : range) w += it.bs;
  for (auto &p : halo.packed)
    if (p.first == w) unit = p.second;
  if (unit == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)w, MPIU_REAL, &unit));
    PetscCallMPI(MPI_Type_commit(&unit));
    halo.packed.push_back({w, unit});
  }
  // Owned values straight into the extended arrays; the send list's packed, item after item, into the root part of
  // buf; the ghosts' unpacked from its leaf part.
  const size_t ns = halo.send.size();
  halo.buf.resize((ns + (size_t)halo.nsf) * w);
  PetscReal *root = halo.buf.data(), *leaf = halo.buf.data() + ns * w;
  for (const HaloItem &it : range) {
    Field<PetscReal> f;
    PetscCall(f.Get(P->swarm, it.field));
    PetscReal *e = ItemArray(it, nx);
    std::copy(f.data, f.data + (size_t)n * it.bs, e);
    for (size_t s = 0; s < ns; s++)
      for (PetscInt c = 0; c < it.bs; c++) root[s * w + off + c] = f.data[(size_t)halo.send[s] * it.bs + c];
    off += it.bs;
  }
  PetscCall(HaloExchange(halo, unit, root, leaf));
  off = 0;
  for (const HaloItem &it : range) {
    PetscReal *e = ItemArray(it, nx), *eg = e + (size_t)n * it.bs;
    for (PetscInt g = 0; g < halo.nsf; g++)
      for (PetscInt c = 0; c < it.bs; c++) eg[g * it.bs + c] = leaf[(size_t)g * w + off + c];
    const PetscReal *sg = it.ext_vec2 ? MirrorSigns<Vec2>() : it.ext_stress ? MirrorSigns<Stress>() : nullptr;
    MirrorFill(halo, it.bs * sizeof(PetscReal), reinterpret_cast<char *>(e), sg);
    off += it.bs;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<Vec2> &ext)
{
  return UpdateField(P, fname, ext);
}
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscReal> &ext)
{
  return UpdateField(P, fname, ext);
}
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<Stress> &ext)
{
  return UpdateField(P, fname, ext);
}
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscInt> &ext)
{
  return UpdateField(P, fname, ext);
}
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscInt64> &ext)
{
  return UpdateField(P, fname, ext);
}
} // namespace mcsph
