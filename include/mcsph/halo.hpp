#pragma once
// The particle halo (src/parallel/halo.cpp): ghost copies of other ranks' particles that lie within one kernel
// support of the largest h plus the pair-list skin of this rank's cell region, exchanged with a PetscSF whose roots
// are the send list (the owned particles another rank needs, packed before each exchange) and whose leaves are the
// ghost slots. Ghost values live in extended arrays outside the
// DMSwarm (index i < n: owned particle i of the swarm; n <= i < n + ng: ghost i - n), so they are never counted,
// written or migrated.
//
// Ghost positions are not shifted by a period: every distance in mcsph goes through Domain::Separation (minimum
// image), so a ghost keeps the coordinates of its owner and a pair across a periodic boundary sees bit for bit the
// separation it has on one rank. With the pair list in particle-id order (PairListOrder) every sum over neighbours
// is then taken in the same order on any number of ranks.
//
// Axisymmetric geometry (x = r, y = z; docs/method.md, "Axisymmetric geometry") adds mirror images: every owned or
// ghost particle within the reach of the axis r = 0 gets an image at (-r, z) in the extended arrays after the
// ghosts, [n + nsf, n + ng), whose values are its source's reflected: a vector's r component and a tensor's rz
// components change sign, scalars are copied. An image's id is -(pid + 1), so the pair order stays unique and the
// same on any number of ranks.
#include <initializer_list>
#include <utility>
#include <vector>
#include <petscsf.h>
#include "mcsph/vec2.hpp"

namespace mcsph {
struct _p_Particles;

// The rectangle of cells one rank owns in the DMDA cell DM: the region DMSwarmMigrate places its particles in.
struct RankRegion {
  PetscReal lo[2], hi[2];
};

struct Halo {
  PetscSF                 sf = nullptr;   // roots: the send list; leaves: ghost slots [0, nsf) (extended n + k)
  std::vector<PetscInt>   send;           // the owned particle of each root, by destination rank
  PetscInt                n = 0, ng = 0;  // owned; ghosts and mirror images in the extended arrays
  PetscInt                nsf    = 0;     // ghosts from the SF: [n, n + nsf); images: [n + nsf, n + ng)
  bool                    mirror = false; // axisymmetric: mirror images of the particles near the axis r = 0
  std::vector<PetscInt>   mirror_src;     // extended index of each image's source
  PetscMPIInt             rank = 0, size = 1;
  PetscInt                nproc[2] = {1, 1}; // DMDA process grid; rank = px + py nproc[0]
  std::vector<PetscInt>   estart[2];         // first cell of each process column/row, and the cell count at the end
  std::vector<RankRegion> regions;           // by rank
  PetscReal               reach = 0.0;       // kernel support of the largest h plus the pair-list skin
  std::vector<PetscInt>   sends_per_rank;    // ghosts this rank provides to each rank (the last build)
  PetscBool    stale = PETSC_FALSE; // some particle on some rank moved more than half the skin (StageCheckFinite)
  MPI_Datatype vec2 = MPI_DATATYPE_NULL, stress = MPI_DATATYPE_NULL;
  std::vector<std::pair<PetscInt, MPI_Datatype>> packed; // contiguous reals of each width used by HaloUpdateFields
  mutable std::vector<PetscReal>                 buf;    // scratch: the send list's packed values, then the ghosts
};

// Extended per-particle arrays: [0, n) the owned values, [n, n + ng) the ghosts. m, h, body and pid are refreshed
// when the halo is built (they do not change between builds); the rest when a stage needs them (SimStep).
struct Ghosted {
  std::vector<Vec2>       x, x_star, v, v_prev, v_star;
  std::vector<PetscReal>  m, h, rho, p, e; // e: read at a neighbour only by the artificial viscosity remedy
  std::vector<PetscReal>  alpha;           // the Morris & Monaghan switch's alpha_i
  std::vector<Stress>     S;
  std::vector<PetscInt>   body;
  std::vector<PetscInt64> pid;
};

// Rank regions from the DMDA ownership ranges; checks every rank owns at least one cell in each direction (a cell is
// at least one kernel support plus skin wide, so a ghost never has to come from beyond a neighbouring rank).
PetscErrorCode HaloSetUp(_p_Particles *P, PetscReal reach);
// The rank whose region contains x (cells clamped to the domain, as the cell list does).
PetscMPIInt    HaloOwnerOf(const _p_Particles *P, Vec2 x);
// Collective. After migration: selects the owned particles within reach of another rank's region (periodic images
// and corners included), builds the SF and fills the constant extended fields (m, h, body, pid) and x.
// xbuild (optional, the owned particles' positions): select and place the ghosts by these positions instead of the
// current ones (a restart rebuilding the checkpointed run's pair list from its build positions).
PetscErrorCode HaloBuild(_p_Particles *P, const Vec2 *xbuild = nullptr);
PetscErrorCode HaloDestroy(Halo *halo);

// Collective. Fills the ghost slots ext[n .. n + nsf) from the owners' ext[0 .. n), items of type unit, then the
// mirror images from their sources: signs (itemsize / sizeof(PetscReal) of them, for real-valued items) is the
// reflection of each component, null for a copy (scalars, integers).
PetscErrorCode HaloBcast(const Halo &halo, MPI_Datatype unit, size_t itemsize, void *ext,
                         const PetscReal *signs = nullptr);

// The reflection r -> -r of a value of each type, component by component: a vector's r component and the rz
// components of a tensor change sign (Stress xx xy yy zz, Grad2 xx xy yx yy), scalars do not.
template <class T>
inline const PetscReal *MirrorSigns()
{
  return nullptr;
}
template <>
inline const PetscReal *MirrorSigns<Vec2>()
{
  static const PetscReal s[2] = {-1.0, 1.0};
  return s;
}
template <>
inline const PetscReal *MirrorSigns<Stress>()
{
  static const PetscReal s[4] = {1.0, -1.0, 1.0, 1.0};
  return s;
}
template <>
inline const PetscReal *MirrorSigns<Grad2>()
{
  static const PetscReal s[4] = {1.0, -1.0, -1.0, 1.0};
  return s;
}

template <class T>
MPI_Datatype HaloUnit(const Halo &halo);
template <>
inline MPI_Datatype HaloUnit<PetscReal>(const Halo &)
{
  return MPIU_REAL;
}
template <>
inline MPI_Datatype HaloUnit<Vec2>(const Halo &h)
{
  return h.vec2;
}
template <>
inline MPI_Datatype HaloUnit<Stress>(const Halo &h)
{
  return h.stress;
}
template <>
inline MPI_Datatype HaloUnit<Grad2>(const Halo &h)
{
  return h.stress; // four contiguous reals, as Stress
}
template <>
inline MPI_Datatype HaloUnit<PetscInt>(const Halo &)
{
  return MPIU_INT;
}
template <>
inline MPI_Datatype HaloUnit<PetscInt64>(const Halo &)
{
  return MPIU_INT64;
}

// Collective. ext (resized to n + ng) gets the owned values of a per-particle array in [0, n) already; fills the
// ghosts.
template <class T>
PetscErrorCode HaloUpdateArray(const Halo &halo, std::vector<T> &ext)
{
  PetscFunctionBeginUser;
  PetscCheck((PetscInt)ext.size() >= halo.n + halo.ng, PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "Extended array of %zu entries for %" PetscInt_FMT " owned and %" PetscInt_FMT " ghost particles",
             ext.size(), halo.n, halo.ng);
  PetscCall(HaloBcast(halo, HaloUnit<T>(halo), sizeof(T), ext.data(), MirrorSigns<T>()));
  PetscFunctionReturn(0);
}

// Collective. Copies swarm field fname into ext[0, n) and fills the ghosts: the halo refresh a stage asks for.
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<Vec2> &ext);
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscReal> &ext);
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<Stress> &ext);
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscInt> &ext);
PetscErrorCode HaloUpdateField(_p_Particles *P, const char fname[], std::vector<PetscInt64> &ext);

// One real-valued swarm field and its extended array, for HaloUpdateFields.
struct HaloItem {
  const char             *field      = nullptr;
  PetscInt                bs         = 0; // reals per particle
  std::vector<PetscReal> *ext_real   = nullptr;
  std::vector<Vec2>      *ext_vec2   = nullptr;
  std::vector<Stress>    *ext_stress = nullptr;
  HaloItem()                         = default;
  HaloItem(const char *f, std::vector<PetscReal> &e) : field(f), bs(1), ext_real(&e) { }
  HaloItem(const char *f, std::vector<Vec2> &e) : field(f), bs(2), ext_vec2(&e) { }
  HaloItem(const char *f, std::vector<Stress> &e) : field(f), bs(4), ext_stress(&e) { }
};
// Collective. HaloUpdateField for several real-valued fields at once, packed into one message per neighbouring
// rank: a stage's refresh costs one exchange, whatever the number of fields it needs.
PetscErrorCode        HaloUpdateFields(_p_Particles *P, const HaloItem *items, size_t nitems);
inline PetscErrorCode HaloUpdateFields(_p_Particles *P, std::initializer_list<HaloItem> items)
{
  return HaloUpdateFields(P, items.begin(), items.size());
}
} // namespace mcsph
