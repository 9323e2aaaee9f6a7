#pragma once
// Cases registered by name (-mcsph_case), each a folder src/cases/<case>/: its geometry and options (case.cpp), its
// measurement (metrics.cpp) and its options file options/<case>.opts. A case builds a Scene: bodies, their
// particles and materials, the initial state, the case's own options and its measurement. No stepping code lives in
// a case.
#include <cmath>
#include <functional>
#include <string>
#include <vector>
#include "mcsph/sim.hpp"

namespace mcsph {
struct BodyParticles {
  std::vector<Vec2>      x;
  std::vector<PetscReal> dx;
  std::vector<Vec2>      v; // per-particle initial velocity; empty: the body's v0
  PetscReal              cantilever_root = 0.0, cantilever_length = 0.0; // the velocity profile cantilever, if any
};

struct Scene;
// The case's measurement of a run (monitor.hpp Metrics), made from the scene once the particles exist; empty: none.
typedef std::function<PetscErrorCode(Sim, const Scene &, Metrics **)> MeasureFn;

struct Scene {
  std::vector<Body>          bodies;
  std::vector<BodyParticles> particles;
  PetscBool                  periodic[2]  = {PETSC_FALSE, PETSC_FALSE};
  PetscReal                  period_lo[2] = {0, 0}, period_hi[2] = {0, 0};
  PetscReal                  t_end     = 0.0;    // default -ts_max_time (after first contact)
  PetscReal                  t_contact = 0.0;    // gap / closing speed
  std::vector<Vec2>          gauges;             // initial gauge positions (low_velocity)
  std::vector<PetscReal>     gauge_depth;        // gauge distance from the contact face
  MeasureFn                  measure;            // the case's (a named case) or -mcsph_scene_measure's (a scene)
  PetscReal                  particle_bound = 0; // at most this many particles (CaseReserve, before each fill)
};

// The cases are one table in src/cases/registry.cpp ({name, create function, description}): adding a case is a row.
typedef PetscErrorCode (*CaseCreateFn)(Sim, Scene *);
PetscErrorCode CaseRegisterAll();
// Builds the scene of the named case; an unknown name is an error listing the valid names.
PetscErrorCode CaseCreate(Sim sim, const char name[], Scene *scene);
// The -help text of -mcsph_case: every registered case with its one-line description.
PetscErrorCode CaseListNames(std::string *names); // the -mcsph_case help: names, descriptions, options files
PetscErrorCode CaseListAll(std::vector<std::string> *names);
// The case's options file (options/<case>.opts; options/scenes/ for the scene, a directory of scene files).
PetscErrorCode CaseOptionsFile(const char name[], std::string *path);

// Before a case fills a body: adds at most `bound` particles to the scene's count and stops with a clear error when
// the scene would need more particles than a PetscInt indexes or more memory than -mcsph_memory_limit allows (the
// machine's memory by default), before anything is allocated. what names the body in the message.
PetscErrorCode                 CaseReserve(Sim sim, Scene *sc, PetscReal bound, const char what[]);
// The lattice points a rectangle of lx by ly (or the bounding box of a shape) holds at most at spacing dx.
[[nodiscard]] inline PetscReal LatticeBound(PetscReal lx, PetscReal ly, PetscReal dx) noexcept
{
  return (std::abs(lx) / dx + 3.0) * (std::abs(ly) / dx + 3.0);
}

// Helpers for case files: lattice fills of simple shapes and the body options every case shares.
void           FillRectangle(BodyParticles &bp, PetscReal x0, PetscReal x1, PetscReal y0, PetscReal y1, PetscReal dx);
void           FillDisc(BodyParticles &bp, Vec2 c, PetscReal R, PetscReal dx, Vec2 lattice_origin);
PetscErrorCode BodySetFromOptions(Sim sim, Body &b, const char default_material[]);

// What every impact case shares: impact velocity, spacing and gap (-mcsph_velocity, -mcsph_dx, -mcsph_gap, read and
// checked in one place with the case's defaults), and its two bodies: "projectile" moving at v along +x onto
// "target" at rest, each with its material options.
struct Impact {
  PetscReal v, dx, gap;
};
PetscErrorCode ImpactSetFromOptions(Sim sim, const char casename[], Impact *imp);
PetscErrorCode ImpactCreateBodies(Sim sim, const Impact &imp, Scene *sc);
} // namespace mcsph
