// Case registry (-mcsph_case) and the shape-filling and body-option helpers the case files share.
#include <cmath>
#include <cstring>
#include "mcsph/case.hpp"

namespace mcsph {
PetscErrorCode CaseCreate_LowVelocity(Sim, Scene *);
PetscErrorCode CaseCreate_HighVelocity(Sim, Scene *);
PetscErrorCode CaseCreate_PlateImpact(Sim, Scene *);
PetscErrorCode CaseCreate_Scene(Sim, Scene *);

// The cases: each name written once, here; the PetscFunctionList and the -help listing come from this table.
static const struct {
  const char  *name;
  CaseCreateFn create;
  const char  *description;
  const char  *options_file; // under options/: the case's defaults written out (a directory of files for the scene)
} CaseTable[] = {
  // clang-format off
  {"low_velocity",  CaseCreate_LowVelocity,
   "paper 7.1: aluminium projectile onto a target at 400 m/s, five gauges", "low_velocity.opts"},
  {"high_velocity", CaseCreate_HighVelocity,
   "paper 7.2: aluminium disc onto a 2 mm plate at 3.1 km/s",               "high_velocity.opts"},
  {"plate_impact",  CaseCreate_PlateImpact,
   "planar symmetric impact, periodic across: 1D Rankine-Hugoniot checks",  "plate_impact.opts"},
  {"scene",         CaseCreate_Scene,
   "bodies from options: -mcsph_scene_bodies",                              "scenes/"},
  // clang-format on
};

static PetscFunctionList CaseList = nullptr;

static PetscErrorCode CaseFinalizePackage()
{
  PetscFunctionBeginUser;
  PetscCall(PetscFunctionListDestroy(&CaseList));
  PetscFunctionReturn(0);
}

PetscErrorCode CaseRegisterAll()
{
  PetscFunctionBeginUser;
  if (CaseList) PetscFunctionReturn(0);
  PetscCall(PetscRegisterFinalize(CaseFinalizePackage)); // the list goes with PetscFinalize, as PETSc's own do
  for (const auto &c : CaseTable) PetscCall(PetscFunctionListAdd(&CaseList, c.name, c.create));
  PetscFunctionReturn(0);
}

// The registered names, ", "-separated.
static std::string CaseNames()
{
  std::string names;
  for (const auto &c : CaseTable) names += std::string(names.empty() ? "" : ", ") + c.name;
  return names;
}

PetscErrorCode CaseListNames(std::string *names)
{
  PetscFunctionBeginUser;
  PetscCall(CaseRegisterAll());
  names->clear();
  for (const auto &c : CaseTable)
    *names += std::string(names->empty() ? "Case: " : "; ") + c.name + " (" + c.description + "; options/" +
      c.options_file + ")";
  PetscFunctionReturn(0);
}

PetscErrorCode CaseOptionsFile(const char name[], std::string *path)
{
  PetscFunctionBeginUser;
  path->clear();
  for (const auto &c : CaseTable)
    if (!strcmp(c.name, name)) *path = std::string(MCSPH_OPTIONS_DIR) + "/" + c.options_file;
  PetscCheck(!path->empty(), PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown case '%s'", name);
  PetscFunctionReturn(0);
}

PetscErrorCode CaseListAll(std::vector<std::string> *names)
{
  PetscFunctionBeginUser;
  names->clear();
  for (const auto &c : CaseTable) names->push_back(c.name);
  PetscFunctionReturn(0);
}

PetscErrorCode CaseCreate(Sim sim, const char name[], Scene *scene)
{
  CaseCreateFn create = nullptr;

  PetscFunctionBeginUser;
  PetscCall(CaseRegisterAll());
  PetscCall(PetscFunctionListFind(CaseList, name, &create));
  PetscCheck(create, sim->comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown case '%s' for -mcsph_case; valid cases: %s", name,
             CaseNames().c_str());
  PetscCall((*create)(sim, scene));
  PetscCheck(scene->bodies.size() == scene->particles.size() && !scene->bodies.empty(), sim->comm, PETSC_ERR_PLIB,
             "Case %s built an inconsistent scene", name);
  for (size_t b = 0; b < scene->bodies.size(); b++)
    PetscCheck(!scene->particles[b].x.empty(), sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
               "Body %s of case %s has no particles: check its dimensions against -mcsph_dx",
               scene->bodies[b].name.c_str(), name);
  PetscFunctionReturn(0);
}

PetscErrorCode CaseReserve(Sim sim, Scene *sc, PetscReal bound, const char what[])
{
  PetscMPIInt size;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(sim->comm, &size));
  sc->particle_bound += bound;
  const PetscReal n     = sc->particle_bound;
  // Measured: about 2.1 KB a particle for the swarm, halo, pair lists and scratch, plus 128 MB a rank
  // (docs/performance.md, "Memory"); every rank also holds the scene's positions and spacings while it sets up (about
  // 48 bytes a particle).
  const PetscReal bytes = n * (kBytesPerParticle + 48.0 * size) + 128.0e6 * size;
  PetscCheck(n <= (PetscReal)PETSC_MAX_INT, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The scene needs up to %.3g particles with %s, more than PETSc's %d-bit index holds (%.3g); coarsen its "
             "spacing (-mcsph_dx or -mcsph_<body>_dx) or shrink it",
             (double)n, what, (int)(8 * sizeof(PetscInt)), (double)PETSC_MAX_INT);
  PetscCheck(bytes <= sim->memory_limit, sim->comm, PETSC_ERR_MEM,
             "The scene needs up to %.3g particles with %s, about %.3g GB on %d rank(s) (%.1f KB a particle), more "
             "than the %.3g GB allowed; coarsen its spacing or shrink it, or raise the limit with -mcsph_memory_limit "
             "GB",
             (double)n, what, (double)(bytes * 1e-9), (int)size, (double)(kBytesPerParticle * 1e-3),
             (double)(sim->memory_limit * 1e-9));
  PetscFunctionReturn(0);
}

void FillRectangle(BodyParticles &bp, PetscReal x0, PetscReal x1, PetscReal y0, PetscReal y1, PetscReal dx)
{
  const PetscInt nx = (PetscInt)std::llround((x1 - x0) / dx), ny = (PetscInt)std::llround((y1 - y0) / dx);
  for (PetscInt j = 0; j < ny; j++)
    for (PetscInt i = 0; i < nx; i++) {
      bp.x.push_back({x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dx});
      bp.dx.push_back(dx);
    }
}

void FillDisc(BodyParticles &bp, Vec2 c, PetscReal R, PetscReal dx, Vec2 o)
{
  // Square lattice o + (i + 1/2, j + 1/2) dx, kept where the point lies inside the disc.
  const PetscInt i0 = (PetscInt)std::floor((c.x - R - o.x) / dx) - 1,
                 i1 = (PetscInt)std::ceil((c.x + R - o.x) / dx) + 1;
  const PetscInt j0 = (PetscInt)std::floor((c.y - R - o.y) / dx) - 1,
                 j1 = (PetscInt)std::ceil((c.y + R - o.y) / dx) + 1;
  for (PetscInt j = j0; j <= j1; j++)
    for (PetscInt i = i0; i <= i1; i++) {
      const Vec2 p{o.x + (i + 0.5) * dx, o.y + (j + 0.5) * dx};
      if (Norm2(p - c) < R * R) {
        bp.x.push_back(p);
        bp.dx.push_back(dx);
      }
    }
}

PetscErrorCode BodySetFromOptions(Sim sim, Body &b, const char default_material[])
{
  char        prefix[128], opt[160], matname[64];
  std::string names;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "mcsph_%s_", b.name.c_str()));
  PetscCall(PetscStrncpy(matname, default_material, sizeof(matname)));
  for (const auto &m : sim->materials) names += (names.empty() ? "" : ", ") + m.name;
  char title[160];
  PetscCall(PetscSNPrintf(title, sizeof(title), "Body %s: material and constant overrides", b.name.c_str()));
  PetscBool hold = b.hold ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(sim->comm, NULL, title, "mcsph");
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%smaterial", prefix));
  PetscCall(PetscOptionsString(opt, names.c_str(), "BodySetFromOptions", matname, matname, sizeof(matname), NULL));
  PetscCall(MaterialTableFind(sim->materials, matname, b.material));
  PetscCall(MaterialSetFromOptions(PetscOptionsObject, prefix, b.material));
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%se0", prefix));
  PetscCall(
    PetscOptionsReal(opt, "Initial specific internal energy (J/kg)", "BodySetFromOptions", b.e_init, &b.e_init, NULL));
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%shold", prefix));
  PetscCall(PetscOptionsBool(opt, "Hold the body's velocity at its initial value (fixed when at rest): a boundary",
                             "BodySetFromOptions", hold, &hold, NULL));
  PetscOptionsEnd();
  b.hold = hold ? true : false;
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactSetFromOptions(Sim sim, const char casename[], Impact *imp)
{
  char title[128];

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(title, sizeof(title), "Impact (%s)", casename));
  PetscOptionsBegin(sim->comm, NULL, title, "mcsph");
  PetscCall(PetscOptionsReal("-mcsph_velocity", "Impact velocity of the projectile (m/s)", "ImpactSetFromOptions",
                             imp->v, &imp->v, NULL));
  PetscCall(PetscOptionsReal("-mcsph_dx", "Particle spacing dL (m); the finest spacing of a graded body",
                             "ImpactSetFromOptions", imp->dx, &imp->dx, NULL));
  PetscCall(PetscOptionsReal("-mcsph_gap", "Gap between projectile and target surfaces (m); first contact at gap/v",
                             "ImpactSetFromOptions", imp->gap, &imp->gap, NULL));
  PetscOptionsEnd();
  PetscCheck(imp->v > 0.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-mcsph_velocity must be positive, got %g",
             (double)imp->v);
  PetscCheck(imp->dx > 0.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "-mcsph_dx must be positive, got %g", (double)imp->dx);
  PetscCheck(imp->gap >= 0.0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-mcsph_gap must be non-negative (a negative gap makes the bodies overlap), got %g", (double)imp->gap);
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCreateBodies(Sim sim, const Impact &imp, Scene *sc)
{
  PetscFunctionBeginUser;
  sc->bodies.resize(2);
  sc->particles.resize(2);
  sc->bodies[0].name = "projectile";
  sc->bodies[1].name = "target";
  PetscCall(BodySetFromOptions(sim, sc->bodies[0], "aluminium"));
  PetscCall(BodySetFromOptions(sim, sc->bodies[1], "aluminium"));
  sc->bodies[0].v0 = {imp.v, 0.0};
  sc->bodies[0].dx = sc->bodies[1].dx = imp.dx;
  sc->t_contact                       = imp.gap / imp.v;
  PetscFunctionReturn(0);
}
} // namespace mcsph
