#pragma once
// Every DMSwarm call of the application lives behind this header (src/swarm/): field registration, typed field
// access for the stages, particle insertion, migration with particle accounting.
#include <petscdmswarm.h>
#include "mcsph/vec2.hpp"

namespace mcsph {
struct _p_Sim;

namespace field {
// Names of the swarm fields. Positions are DMSwarm's own PIC coordinate field; pid is DMSwarm's persistent id.
inline constexpr const char *x      = "DMSwarmPIC_coor"; // Vec2, positions r
inline constexpr const char *pid    = "DMSwarm_pid";     // PetscInt64, set at creation, never reused
inline constexpr const char *v      = "v";               // Vec2, velocity at t
inline constexpr const char *v_prev = "v_prev";          // Vec2, velocity at t - dt (Eq. 25.3)
inline constexpr const char *v_star = "v_star";          // Vec2, v** of Eq. 23.2
inline constexpr const char *x_star = "x_star";          // Vec2, r* of Eq. 23.3
inline constexpr const char *m      = "m";               // mass (per unit depth)
inline constexpr const char *rho    = "rho";
inline constexpr const char *e      = "e"; // specific internal energy
inline constexpr const char *p      = "p";
inline constexpr const char *S      = "S";    // Stress: Sxx, Sxy, Syy, Szz
inline constexpr const char *h      = "h";    // smoothing length
inline constexpr const char *body   = "body"; // PetscInt body (material) index
} // namespace field

// Typed access to one swarm field between Get and Restore.
template <class T>
struct Field {
  DM          dm   = nullptr;
  const char *name = nullptr;
  T          *data = nullptr;

  PetscErrorCode Get(DM swarm, const char *fname)
  {
    PetscInt      bs;
    PetscDataType type;
    PetscFunctionBeginUser;
    dm   = swarm;
    name = fname;
    PetscCall(DMSwarmGetField(dm, name, &bs, &type, (void **)&data));
    PetscFunctionReturn(0);
  }
  // A field the pipeline may leave unregistered (S without strength, e without the energy equation): when absent,
  // data stays null and Value() reads zero.
  PetscErrorCode GetOptional(DM swarm, const char *fname, bool present)
  {
    PetscFunctionBeginUser;
    if (present) PetscCall(Get(swarm, fname));
    PetscFunctionReturn(0);
  }
  PetscErrorCode Restore()
  {
    PetscFunctionBeginUser;
    if (data) PetscCall(DMSwarmRestoreField(dm, name, NULL, NULL, (void **)&data));
    data = nullptr;
    PetscFunctionReturn(0);
  }
  T                 &operator[](PetscInt i) noexcept { return data[i]; }
  const T           &operator[](PetscInt i) const noexcept { return data[i]; }
  [[nodiscard]] T    Value(PetscInt i) const noexcept { return data ? data[i] : T{}; }
  [[nodiscard]] bool Present() const noexcept { return data != nullptr; }
};

// Creates the DMDA cell DM over sim->domain and the PIC swarm with the fields the pipeline needs (sim->pipeline).
PetscErrorCode SwarmCreate(_p_Sim *sim);
// Appends n particles of one body with positions x and spacing dx (mass rho dx^2 with the body's initial density),
// velocity v (null: the body's velocity), the body's initial internal energy and its EOS pressure; ids continue from
// *next_id.
PetscErrorCode SwarmAddParticles(_p_Sim *sim, PetscInt body, PetscInt n, const Vec2 *x, const PetscReal *dx, const Vec2 *v, PetscInt64 *next_id);
PetscErrorCode SwarmGetLocalSize(_p_Sim *sim, PetscInt *n);
PetscErrorCode SwarmGetSize(_p_Sim *sim, PetscInt *n);
// Wraps periodic coordinates, removes (counting and reporting each, with its mass, momentum and energy) particles
// outside the cell DM's domain, migrates, and checks the global count. *reordered is true when local indices
// changed (index-based structures must be rebuilt).
PetscErrorCode SwarmMigrate(_p_Sim *sim, PetscBool *reordered);
} // namespace mcsph
