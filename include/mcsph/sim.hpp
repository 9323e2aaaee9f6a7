#pragma once
// The simulation object: the particle swarm and its cell DM, the bodies and their materials, the scheme's
// choices and the scratch arrays of the step. Created, configured and destroyed PETSc-style.
#include <string>
#include <vector>
#include <petscdmswarm.h>
#include <petscts.h>
#include "mcsph/material.hpp"
#include "mcsph/neighbours.hpp"
#include "mcsph/strength.hpp"

namespace mcsph {
enum class EnergyVelocity {
  New     = 0,
  Centred = 1
};

struct Body {
  std::string name; // option prefix: -mcsph_<name>_...
  Material    material;
  Vec2        v0{0.0, 0.0};
  PetscReal   dx = 0.0; // particle spacing of the body (finest if graded)
};

struct Scheme {
  PetscReal         hdx                 = 1.3;  // h = hdx * spacing (README "Choice of h")
  PetscReal         cfl                 = 0.05; // dt = cfl * min h / (c + |v|) (README "Energy and the time step")
  PetscReal         skin                = 0.2;  // pair-list skin, in units of the largest h
  strength::Limiter limiter             = strength::Limiter::RadialReturn;
  KernelType        kernel              = KernelType::CubicSpline; // -mcsph_kernel
  EnergyVelocity    energy_velocity     = EnergyVelocity::New;
  PetscBool         predicted_geometry  = PETSC_TRUE; // Eq. 24-25.1 evaluated on r* of Eq. 23.3
  PetscBool         keep_szz            = PETSC_TRUE;
  PetscBool         strength            = PETSC_TRUE;
  PetscReal         artificial_stress   = 0.0;     // eps of Gray et al. (2001); 0: off (README "Numerical stability")
  PetscReal         artificial_stress_n = 4.0;     // exponent n of f_ij^n
  PetscReal         av_alpha = 0.0, av_beta = 0.0; // artificial viscosity (Monaghan 1992); 0, 0: off
  Vec2              g{0.0, 0.0};
};

// Per-particle quantities that live only within one step (not migrated).
struct Scratch {
  std::vector<Vec2>      acc;    // accelerations of the current stage
  std::vector<PetscReal> divv;   // velocity divergence (Eq. 7)
  std::vector<PetscReal> dedt;   // energy rate (Eq. 16)
  std::vector<Grad2>     L;      // velocity gradient (Eqs. 7-8)
  std::vector<Vec2>      xstart; // positions at the start of the step
  std::vector<PetscReal> rho_n;  // densities at the start of the step (the deviatoric force used them)
  std::vector<PetscReal> vol;    // m / rho of the current stage
  std::vector<PetscReal> pr;     // p / rho^2
  std::vector<Stress>    Sr_n;   // S / rho^2 of the deviatoric force, kept for the energy equation
  std::vector<PetscReal> rate;   // max(|a|/h, (div v)^2) of the last step, for the next step's limit
  std::vector<Stress>    R;      // artificial stress of each particle (when -mcsph_artificial_stress > 0)
};

struct Metrics;  // case-specific measurements (monitor.hpp)
struct Monitors; // monitor and output state (monitor.hpp)

struct Counters {
  PetscInt       steps        = 0;
  PetscInt       escaped      = 0; // particles that left the cell DM's domain, removed with accounting
  PetscReal      escaped_mass = 0.0, escaped_px = 0.0, escaped_py = 0.0, escaped_energy = 0.0;
  PetscLogDouble pair_evaluations = 0.0;
};

struct _p_Sim {
  MPI_Comm               comm = MPI_COMM_NULL;
  std::string            case_name;
  DM                     swarm = nullptr, celldm = nullptr;
  std::vector<Body>      bodies;
  std::vector<Material>  materials; // the table read from share/
  Scheme                 scheme;
  Domain                 domain;
  CellList               cells;
  PairList               pairs; // pairs on the geometry at the start of the step
  PairGeometry           geom_n, geom_star;
  Scratch                scratch;
  Counters               counters;
  PetscReal              t_end     = 0.0; // time after first contact at which the run stops
  PetscReal              t_contact = 0.0; // first contact, relative to the initial time (TS starts at -t_contact)
  PetscReal              dt_fixed  = 0.0; // -ts_dt when the CFL step is switched off
  PetscBool              adaptive  = PETSC_TRUE;
  PetscReal              E0 = 0.0, P0x = 0.0, P0y = 0.0, Pscale = 0.0;
  PetscInt               N0       = 0;
  Metrics               *metrics  = nullptr;
  Monitors              *monitors = nullptr;
  std::vector<Vec2>      gauges; // current (Lagrangian) gauge positions
  std::vector<PetscReal> gauge_depth;
  PetscBool              strict             = PETSC_FALSE;
  char                   diverged_msg[1024] = {0};
};
typedef _p_Sim *Sim;

PetscErrorCode SimCreate(MPI_Comm comm, Sim *sim);
PetscErrorCode SimSetFromOptions(Sim sim);
PetscErrorCode SimSetUp(Sim sim);
PetscErrorCode SimDestroy(Sim *sim);

// One MCSPH step of size dt (paper Eqs. 22-29, 33-35), then migration. Sets *ok false on a non-finite value, with
// sim->diverged_msg naming the field, particle id, position and time.
PetscErrorCode SimStep(Sim sim, PetscReal t, PetscReal dt, PetscBool *ok);
// Rebuilds the cell and pair lists on the current positions (set-up; the step rebuilds them when stale).
PetscErrorCode SimBuildNeighbours(Sim sim);
// CFL-limited step from the EOS sound speed and the shear modulus.
PetscErrorCode SimComputeStableStep(Sim sim, PetscReal *dt);
// Global sums for the conservation monitor.
struct Totals {
  PetscReal mass, px, py, kinetic, internal, total;
  PetscInt  n;
};
PetscErrorCode SimComputeTotals(Sim sim, Totals *tot);
} // namespace mcsph
