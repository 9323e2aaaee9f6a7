#pragma once
// Global sums that do not depend on the rank layout or the order of the terms (src/parallel/reduce.cpp), so that a
// metric summed over particles is the same on N ranks as on one. Each term is rounded to a multiple of 2^-96 times
// a power of two above the largest |term| of its slot (a relative error of 1e-29 of that term, far below double
// precision), the rounded terms are added exactly as integers, and the exact total is rounded once to a double.
#include <vector>
#include <petscsys.h>

namespace mcsph {
class ExactSum {
public:
  explicit ExactSum(PetscInt nslots) : nslots_(nslots) { }
  void           Add(PetscInt slot, PetscReal v) { terms_.push_back({slot, v}); }
  // Collective: out[s] is the sum over all ranks of the terms added to slot s. A non-finite term makes the slot's
  // sum the plain (non-finite) sum.
  PetscErrorCode Reduce(MPI_Comm comm, PetscReal *out) const;

private:
  struct Term {
    PetscInt  slot;
    PetscReal v;
  };
  PetscInt          nslots_;
  std::vector<Term> terms_;
};
} // namespace mcsph
