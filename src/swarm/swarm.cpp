// DMSwarm (PIC) with a DMDA cell DM: creation, field registration, insertion and migration with accounting.
#include <vector>
#include <cstdlib>
#include <petscdmda.h>
#include <petsc/private/dmswarmimpl.h>
#include "mcsph/sim.hpp"
#include "mcsph/swarm.hpp"
#include "mcsph/log.hpp"

namespace mcsph {
PetscErrorCode SwarmCreate(_p_Sim *sim)
{
  const Domain &dom = sim->domain;

  PetscInt procs[2] = {PETSC_DECIDE, PETSC_DECIDE};

  PetscFunctionBeginUser;
  // The rank layout is the DMDA's, or -da_processors_x/y (read here: the cell DM takes no other DMDA option, as its
  // grid is the neighbour-cell grid).
  PetscOptionsBegin(sim->comm, NULL, "Rank layout of the cell DM (README \"Running on several ranks\")", "mcsph");
  PetscCall(PetscOptionsInt("-da_processors_x", "Ranks along x (default: PETSc decides)", "SwarmCreate", procs[0], &procs[0], NULL));
  PetscCall(PetscOptionsInt("-da_processors_y", "Ranks along y (default: PETSc decides)", "SwarmCreate", procs[1], &procs[1], NULL));
  PetscOptionsEnd();
  // The cell DM's elements are the neighbour cells: ncell elements need ncell + 1 vertices; stencil width 1 so the
  // ghost layer of a rank is one cell, the reach of a kernel support plus skin.
  PetscCall(DMDACreate2d(sim->comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, dom.ncell[0] + 1, dom.ncell[1] + 1, procs[0], procs[1], 1, 1, NULL, NULL, &sim->celldm));
  PetscCall(DMSetUp(sim->celldm));
  PetscCall(DMDASetUniformCoordinates(sim->celldm, dom.lo[0], dom.hi[0], dom.lo[1], dom.hi[1], 0.0, 0.0));
  PetscCall(DMDASetElementType(sim->celldm, DMDA_ELEMENT_Q1));

  PetscCall(DMCreate(sim->comm, &sim->swarm));
  PetscCall(PetscObjectSetName((PetscObject)sim->swarm, "particles"));
  PetscCall(DMSetType(sim->swarm, DMSWARM));
  PetscCall(DMSetDimension(sim->swarm, 2));
  PetscCall(DMSwarmSetType(sim->swarm, DMSWARM_PIC));
  PetscCall(DMSwarmSetCellDM(sim->swarm, sim->celldm));
  PetscCall(DMSwarmInitializeFieldRegister(sim->swarm));
  // DMSwarm's own fields (PIC coordinates, pid, rank, cell id) and ours, recorded as registered.
  std::vector<std::string> &reg = sim->pipeline.fields;
  reg                           = {"DMSwarm_pid", "DMSwarm_rank", "DMSwarmPIC_coor", "DMSwarm_cellid"};
  auto add                      = [&](const char *name, PetscInt bs, PetscDataType type) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(DMSwarmRegisterPetscDatatypeField(sim->swarm, name, bs, type));
    reg.push_back(name);
    PetscFunctionReturn(0);
  };
  PetscCall(add(field::v, 2, PETSC_REAL));
  PetscCall(add(field::v_prev, 2, PETSC_REAL));
  PetscCall(add(field::v_star, 2, PETSC_REAL));
  PetscCall(add(field::x_star, 2, PETSC_REAL));
  PetscCall(add(field::m, 1, PETSC_REAL));
  PetscCall(add(field::rho, 1, PETSC_REAL));
  // e only with the energy equation, S only with strength (README "Effects and the pipeline").
  if (sim->pipeline.has_e) PetscCall(add(field::e, 1, PETSC_REAL));
  PetscCall(add(field::p, 1, PETSC_REAL));
  if (sim->pipeline.has_S) PetscCall(add(field::S, 4, PETSC_REAL));
  PetscCall(add(field::h, 1, PETSC_REAL));
  PetscCall(add(field::body, 1, PETSC_INT));
  PetscCall(DMSwarmFinalizeFieldRegister(sim->swarm));
  PetscCall(DMSwarmSetLocalSizes(sim->swarm, 0, 1024));
  PetscFunctionReturn(0);
}

PetscErrorCode SwarmGetLocalSize(_p_Sim *sim, PetscInt *n)
{
  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(sim->swarm, n));
  PetscFunctionReturn(0);
}

PetscErrorCode SwarmGetSize(_p_Sim *sim, PetscInt *n)
{
  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetSize(sim->swarm, n));
  PetscFunctionReturn(0);
}

PetscErrorCode SwarmAddParticles(_p_Sim *sim, PetscInt b, PetscInt n, const Vec2 *xin, const PetscReal *dx, const Vec2 *vin, PetscInt64 *next_id, const PetscInt64 *ids)
{
  PetscInt          n0;
  Field<Vec2>       x, v, vp, vs, xs;
  Field<PetscReal>  m, rho, e, p, h;
  Field<Stress>     S;
  Field<PetscInt>   body;
  Field<PetscInt64> pid;
  const Material   &mat = sim->bodies[b].material;

  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(sim->swarm, &n0));
  PetscCall(DMSwarmAddNPoints(sim->swarm, n));
  PetscCall(x.Get(sim->swarm, field::x));
  PetscCall(v.Get(sim->swarm, field::v));
  PetscCall(vp.Get(sim->swarm, field::v_prev));
  PetscCall(vs.Get(sim->swarm, field::v_star));
  PetscCall(xs.Get(sim->swarm, field::x_star));
  PetscCall(m.Get(sim->swarm, field::m));
  PetscCall(rho.Get(sim->swarm, field::rho));
  PetscCall(e.GetOptional(sim->swarm, field::e, sim->pipeline.has_e));
  PetscCall(p.Get(sim->swarm, field::p));
  PetscCall(h.Get(sim->swarm, field::h));
  PetscCall(S.GetOptional(sim->swarm, field::S, sim->pipeline.has_S));
  PetscCall(body.Get(sim->swarm, field::body));
  PetscCall(pid.Get(sim->swarm, field::pid));
  const Body &bd = sim->bodies[b];
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt q = n0 + k;
    x[q]             = xin[k];
    xs[q]            = xin[k];
    v[q] = vp[q] = vs[q] = vin ? vin[k] : bd.v0;
    m[q]                 = mat.rho0() * dx[k] * dx[k];
    rho[q]               = mat.rho0();
    if (e.Present()) e[q] = bd.e_init;
    p[q] = eos::Pressure(mat.eos, mat.rho0(), bd.e_init);
    h[q] = sim->scheme.hdx * dx[k];
    if (S.Present()) S[q] = {0.0, 0.0, 0.0, 0.0};
    body[q] = b;
    pid[q]  = ids ? ids[k] : (*next_id)++;
  }
  PetscCall(pid.Restore());
  PetscCall(body.Restore());
  PetscCall(S.Restore());
  PetscCall(h.Restore());
  PetscCall(p.Restore());
  PetscCall(e.Restore());
  PetscCall(rho.Restore());
  PetscCall(m.Restore());
  PetscCall(xs.Restore());
  PetscCall(vs.Restore());
  PetscCall(vp.Restore());
  PetscCall(v.Restore());
  PetscCall(x.Restore());
  PetscFunctionReturn(0);
}

PetscErrorCode SwarmMigrate(_p_Sim *sim, PetscBool *reordered)
{
  const Domain           &dom = sim->domain;
  PetscInt                n, nglobal_before, nglobal_after, nremoved = 0, nremoved_global;
  std::vector<PetscInt64> ids_before;
  std::vector<PetscInt>   out;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(MCSPH_Migrate, 0, 0, 0, 0));
  PetscCall(DMSwarmGetSize(sim->swarm, &nglobal_before));
  PetscCall(DMSwarmGetLocalSize(sim->swarm, &n));
  {
    Field<Vec2>       x;
    Field<PetscInt64> pid;
    PetscCall(x.Get(sim->swarm, field::x));
    PetscCall(pid.Get(sim->swarm, field::pid));
    ids_before.assign(pid.data, pid.data + n);
    for (PetscInt q = 0; q < n; q++) {
      for (int d = 0; d < 2; d++) {
        if (!dom.periodic[d]) continue;
        PetscReal *c = d == 0 ? &x[q].x : &x[q].y;
        *c -= dom.Length(d) * std::floor((*c - dom.lo[d]) / dom.Length(d));
        if (*c >= dom.hi[d]) *c = dom.lo[d]; // round-off at the upper edge
      }
      if (!dom.Contains(x[q])) out.push_back(q);
    }
    PetscCall(pid.Restore());
    PetscCall(x.Restore());
  }
  if (!out.empty()) {
    // A particle outside the cell DM's domain would be deleted silently by DMSwarmMigrate: remove it here, report
    // it and keep its mass, momentum and energy in the books so the conservation monitor stays honest.
    Field<Vec2>       x, v;
    Field<PetscReal>  m, e, rho;
    Field<Stress>     S;
    Field<PetscInt>   body;
    Field<PetscInt64> pid;
    PetscCall(x.Get(sim->swarm, field::x));
    PetscCall(v.Get(sim->swarm, field::v));
    PetscCall(m.Get(sim->swarm, field::m));
    PetscCall(e.GetOptional(sim->swarm, field::e, sim->pipeline.has_e));
    PetscCall(rho.Get(sim->swarm, field::rho));
    PetscCall(S.GetOptional(sim->swarm, field::S, sim->pipeline.has_S));
    PetscCall(body.Get(sim->swarm, field::body));
    PetscCall(pid.Get(sim->swarm, field::pid));
    for (PetscInt q : out) {
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "mcsph: particle %" PetscInt64_FMT " left the domain at (%g, %g) m with velocity (%g, %g) m/s; removed and accounted\n", (PetscInt64)pid[q], (double)x[q].x, (double)x[q].y, (double)v[q].x, (double)v[q].y));
      sim->counters.escaped_mass += m[q];
      sim->counters.escaped_px += m[q] * v[q].x;
      sim->counters.escaped_py += m[q] * v[q].y;
      sim->counters.escaped_energy += m[q] * (0.5 * Norm2(v[q]) + (e.Present() ? e[q] : StoredElasticEnergy(sim->bodies[body[q]].material, rho[q], S.Value(q))));
    }
    PetscCall(pid.Restore());
    PetscCall(body.Restore());
    PetscCall(S.Restore());
    PetscCall(rho.Restore());
    PetscCall(e.Restore());
    PetscCall(m.Restore());
    PetscCall(v.Restore());
    PetscCall(x.Restore());
    for (auto it = out.rbegin(); it != out.rend(); ++it) PetscCall(DMSwarmRemovePointAtIndex(sim->swarm, *it));
    nremoved = (PetscInt)out.size();
  }
  PetscCall(MPIU_Allreduce(&nremoved, &nremoved_global, 1, MPIU_INT, MPI_SUM, sim->comm));
  sim->counters.escaped += nremoved_global;
  {
    // DMSwarmMigrate over the DMDA cell DM moves a particle to a neighbouring rank only (and deletes one it cannot
    // place). A particle going further (a periodic wrap across three or more ranks, a restart on another rank
    // count) goes with DMSwarm's basic migration to the rank whose region holds it (DMSwarm_rank); PETSc 3.18 selects
    // the migration type only through the private DM_Swarm.
    const Halo &halo = sim->halo;
    PetscInt    nnow;
    PetscBool   far = PETSC_FALSE, far_any;
    Field<Vec2> x;
    PetscCall(DMSwarmGetLocalSize(sim->swarm, &nnow));
    PetscCall(x.Get(sim->swarm, field::x));
    const PetscInt px = halo.rank % halo.nproc[0], py = halo.rank / halo.nproc[0];
    for (PetscInt q = 0; q < nnow && !far; q++) {
      const PetscMPIInt o = HaloOwnerOf(sim, x[q]);
      if (std::abs(o % halo.nproc[0] - px) > 1 || std::abs(o / halo.nproc[0] - py) > 1) far = PETSC_TRUE;
    }
    PetscCall(MPIU_Allreduce(&far, &far_any, 1, MPIU_BOOL, MPI_LOR, sim->comm));
    if (far_any) {
      PetscInt *r;
      PetscCall(DMSwarmGetField(sim->swarm, DMSwarmField_rank, NULL, NULL, (void **)&r));
      for (PetscInt q = 0; q < nnow; q++) r[q] = HaloOwnerOf(sim, x[q]);
      PetscCall(DMSwarmRestoreField(sim->swarm, DMSwarmField_rank, NULL, NULL, (void **)&r));
    }
    PetscCall(x.Restore());
    if (far_any) {
      DM_Swarm                *sw   = (DM_Swarm *)sim->swarm->data;
      const DMSwarmMigrateType type = sw->migrate_type;
      sw->migrate_type              = DMSWARM_MIGRATE_BASIC;
      PetscCall(DMSwarmMigrate(sim->swarm, PETSC_TRUE));
      sw->migrate_type = type;
    } else PetscCall(DMSwarmMigrate(sim->swarm, PETSC_TRUE));
  }
  PetscCall(DMSwarmGetSize(sim->swarm, &nglobal_after));
  PetscCheck(nglobal_after == nglobal_before - nremoved_global, sim->comm, PETSC_ERR_PLIB, "DMSwarmMigrate lost particles: %" PetscInt_FMT " before, %" PetscInt_FMT " removed outside the domain, %" PetscInt_FMT " after", nglobal_before, nremoved_global, nglobal_after);
  {
    PetscInt          nafter;
    Field<PetscInt64> pid;
    PetscBool         same = PETSC_TRUE, same_global;
    PetscCall(DMSwarmGetLocalSize(sim->swarm, &nafter));
    if (nafter != n) same = PETSC_FALSE;
    else {
      PetscCall(pid.Get(sim->swarm, field::pid));
      for (PetscInt q = 0; q < n && same; q++)
        if (pid[q] != ids_before[q]) same = PETSC_FALSE;
      PetscCall(pid.Restore());
    }
    PetscCall(MPIU_Allreduce(&same, &same_global, 1, MPIU_BOOL, MPI_LAND, sim->comm));
    *reordered = same_global ? PETSC_FALSE : PETSC_TRUE;
  }
  PetscCall(PetscLogEventEnd(MCSPH_Migrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
} // namespace mcsph
