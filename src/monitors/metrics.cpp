// Case metrics: the run's measurement is its case's (src/cases/<case>/metrics.cpp, Scene::measure); here what they
// share: creation, the empty measurement, and the restart state helpers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include "mcsph/case.hpp"
#include "mcsph/monitor.hpp"
#include "mcsph/reduce.hpp"
#include "mcsph/sampling.hpp"
#include "mcsph/swarm.hpp"

namespace mcsph {
namespace {
struct NoMetrics final : Metrics {
  PetscErrorCode Observe(Sim, PetscReal) override { return 0; }
  PetscErrorCode Report(Sim, PetscReal, MetricList &) override { return 0; }
  PetscErrorCode Save(StateList &) const override { return 0; }
  PetscErrorCode Load(MPI_Comm, const StateList &) override { return 0; }
};
} // namespace

// The case's measurement (Scene::measure), or none.
PetscErrorCode MetricsCreate(Sim sim, const Scene &sc, Metrics **m)
{
  PetscFunctionBeginUser;
  *m = nullptr;
  if (sc.measure) PetscCall(sc.measure(sim, sc, m));
  if (!*m) *m = new NoMetrics;
  PetscFunctionReturn(0);
}

PetscErrorCode StateGet(MPI_Comm comm, const StateList &in, const char name[], PetscInt n, std::vector<PetscReal> &v)
{
  PetscFunctionBeginUser;
  for (const auto &e : in)
    if (e.first == name) {
      PetscCheck(n < 0 || (PetscInt)e.second.size() == n, comm, PETSC_ERR_FILE_UNEXPECTED,
                 "Restart: monitor state '%s' has %d values, expected %" PetscInt_FMT, name, (int)e.second.size(), n);
      v = e.second;
      PetscFunctionReturn(0);
    }
  SETERRQ(comm, PETSC_ERR_FILE_UNEXPECTED,
          "Restart: the checkpoint has no monitor state '%s' (written by another case or version?)", name);
}

PetscErrorCode StateGetScalars(MPI_Comm comm, const StateList &in, const char name[],
                               std::initializer_list<PetscReal *> dst)
{
  std::vector<PetscReal> v;
  PetscFunctionBeginUser;
  PetscCall(StateGet(comm, in, name, (PetscInt)dst.size(), v));
  size_t k = 0;
  for (PetscReal *d : dst) *d = v[k++];
  PetscFunctionReturn(0);
}

PetscErrorCode MetricsDestroy(Metrics **m)
{
  PetscFunctionBeginUser;
  delete *m;
  *m = nullptr;
  PetscFunctionReturn(0);
}
} // namespace mcsph
