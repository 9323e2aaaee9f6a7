// Low-velocity impact, paper section 7.1 (Howell & Ball's case): an aluminium projectile 5.0 mm (x) by 12.0 mm at
// 400 m/s onto an aluminium target 22.0 mm by 38.0 mm, 3.0 us after first contact, five gauges on the axis inside
// the target (REFERENCE.md 2.1). The contact face is x = 0 at first contact; the projectile moves in +x.
// Optional graded target spacing as in the paper: -mcsph_low_velocity_graded puts spacing dx in a zone near the
// interface and 2 dx outside it.
#include <cmath>
#include "low_velocity.hpp"

namespace mcsph {
PetscErrorCode CaseCreate_LowVelocity(Sim sim, Scene *sc)
{
  Impact    imp{400.0, 0.25e-3, 0.0};
  PetscReal Lp = 5.0e-3, Hp = 12.0e-3, Lt = 22.0e-3, Ht = 38.0e-3;
  PetscReal fine_depth = 8.0e-3, fine_height = 20.0e-3, gauge0 = 1.8125e-3, gauge_step = 3.625e-3;
  PetscBool graded = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(ImpactSetFromOptions(sim, "low_velocity", &imp));
  const PetscReal dx = imp.dx, gap = imp.gap;
  PetscOptionsBegin(sim->comm, NULL, "Low-velocity impact (paper section 7.1)", "mcsph");
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_projectile_length", "Projectile length along x (m)",
                             "CaseCreate_LowVelocity", Lp, &Lp, NULL));
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_projectile_height", "Projectile height along y (m)",
                             "CaseCreate_LowVelocity", Hp, &Hp, NULL));
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_target_length", "Target length along x (m)", "CaseCreate_LowVelocity",
                             Lt, &Lt, NULL));
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_target_height", "Target height along y (m)", "CaseCreate_LowVelocity",
                             Ht, &Ht, NULL));
  PetscCall(PetscOptionsBool("-mcsph_low_velocity_graded",
                             "Graded target: spacing dx near the interface, 2 dx elsewhere", "CaseCreate_LowVelocity",
                             graded, &graded, NULL));
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_fine_depth", "Depth of the fine zone of a graded target (m)",
                             "CaseCreate_LowVelocity", fine_depth, &fine_depth, NULL));
  PetscCall(PetscOptionsReal("-mcsph_low_velocity_fine_height", "Height of the fine zone of a graded target (m)",
                             "CaseCreate_LowVelocity", fine_height, &fine_height, NULL));
  PetscOptionsEnd();
  PetscCheck(Lp > 0 && Hp > 0 && Lt > 0 && Ht > 0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Body dimensions must be positive");

  PetscCall(ImpactCreateBodies(sim, imp, sc));

  PetscCall(CaseReserve(sim, sc, LatticeBound(Lp, Hp, dx), "the projectile"));
  PetscCall(CaseReserve(sim, sc, LatticeBound(Lt, Ht, dx), "the target")); // the graded target holds fewer
  FillRectangle(sc->particles[0], -gap - Lp, -gap, -0.5 * Hp, 0.5 * Hp, dx);
  if (!graded) FillRectangle(sc->particles[1], 0.0, Lt, -0.5 * Ht, 0.5 * Ht, dx);
  else {
    // Coarse cells of 2 dx aligned with the fine lattice; the fine zone is a whole number of coarse cells.
    const PetscReal D  = 2.0 * dx;
    const PetscReal fd = D * std::llround(fine_depth / D), fh = D * std::llround(0.5 * fine_height / D);
    PetscCheck(fd > 0 && fh > 0, sim->comm, PETSC_ERR_ARG_OUTOFRANGE,
               "The fine zone must be at least 2 dx deep and high");
    BodyParticles coarse;
    FillRectangle(sc->particles[1], 0.0, fd, -fh, fh, dx);
    FillRectangle(coarse, 0.0, Lt, -0.5 * Ht, 0.5 * Ht, D);
    for (size_t k = 0; k < coarse.x.size(); k++) {
      const Vec2 p = coarse.x[k];
      if (p.x < fd && std::abs(p.y) < fh) continue;
      sc->particles[1].x.push_back(p);
      sc->particles[1].dx.push_back(D);
    }
  }
  sc->t_end   = 3.0e-6;
  sc->measure = LowVelocityMetricsCreate;
  for (PetscInt g = 0; g < 5; g++) {
    sc->gauge_depth.push_back(gauge0 + g * gauge_step);
    sc->gauges.push_back({gauge0 + g * gauge_step, 0.0});
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
