// Planar symmetric impact (REFERENCE.md section 3): an aluminium flyer of length Lf at v onto an aluminium target
// of length Lt at rest, periodic across (y), so the centre stays one-dimensional: the elastic precursor and plastic
// wave (400 m/s) or the single shock (3.1 km/s) can be checked against the 1D Rankine-Hugoniot numbers.
#include <cmath>
#include "plate_impact.hpp"

namespace mcsph {
PetscErrorCode CaseCreate_PlateImpact(Sim sim, Scene *sc)
{
  Impact    imp{400.0, 0.05e-3, 0.0};
  PetscReal Lf = 6.0e-3, Lt = 12.0e-3;
  PetscInt  ny = 16;

  PetscFunctionBeginUser;
  PetscCall(ImpactSetFromOptions(sim, "plate_impact", &imp));
  const PetscReal dx = imp.dx, gap = imp.gap;
  PetscOptionsBegin(sim->comm, NULL, "Planar plate impact (REFERENCE.md section 3)", "mcsph");
  PetscCall(PetscOptionsReal("-mcsph_plate_impact_flyer_length", "Flyer length along x (m)", "CaseCreate_PlateImpact",
                             Lf, &Lf, NULL));
  PetscCall(PetscOptionsReal("-mcsph_plate_impact_target_length", "Target length along x (m)", "CaseCreate_PlateImpact",
                             Lt, &Lt, NULL));
  PetscCall(PetscOptionsInt("-mcsph_plate_impact_rows", "Particle rows across the periodic width",
                            "CaseCreate_PlateImpact", ny, &ny, NULL));
  PetscOptionsEnd();
  PetscCheck(Lf > 0 && Lt > 0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE, "Flyer and target lengths must be positive");
  // Three cells of at least one kernel support plus skin must fit across for the minimum-image pair search.
  PetscCheck(ny >= 9, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-mcsph_plate_impact_rows must be at least 9 (three neighbour cells across; more for larger -mcsph_hdx), "
             "got %" PetscInt_FMT,
             ny);

  PetscCall(ImpactCreateBodies(sim, imp, sc));
  const PetscReal W = ny * dx;
  PetscCall(CaseReserve(sim, sc, LatticeBound(Lf, W, dx), "the flyer"));
  PetscCall(CaseReserve(sim, sc, LatticeBound(Lt, W, dx), "the target"));
  FillRectangle(sc->particles[0], -gap - Lf, -gap, 0.0, W, dx);
  FillRectangle(sc->particles[1], 0.0, Lt, 0.0, W, dx);
  sc->periodic[1]  = PETSC_TRUE;
  sc->period_lo[1] = 0.0;
  sc->period_hi[1] = W;
  sc->t_end        = 1.5e-6;
  sc->measure      = [](Sim s, const Scene &scene, Metrics **m) {
    return PlateImpactMetricsCreate(s, scene, 0.0, m);
  }; // contact face x = 0
  PetscFunctionReturn(0);
}
} // namespace mcsph
