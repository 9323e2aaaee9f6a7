// Order-independent global sums (see reduce.hpp).
#include <cmath>
#include <cstdint>
#include "mcsph/reduce.hpp"

namespace mcsph {
PetscErrorCode ExactSum::Reduce(MPI_Comm comm, PetscReal *out) const
{
  constexpr int          kBits = 96; // fixed-point bits below the slot's top power of two
  std::vector<PetscReal> mx(nslots_, 0.0), gmx(nslots_), plain(nslots_, 0.0), gplain(nslots_);
  std::vector<int64_t>   limbs(3 * nslots_, 0), glimbs(3 * nslots_);
  std::vector<int>       e(nslots_);

  PetscFunctionBeginUser;
  for (const Term &t : terms_) {
    mx[t.slot] = std::max(mx[t.slot], std::isfinite(t.v) ? std::abs(t.v) : PETSC_INFINITY);
    plain[t.slot] += t.v;
  }
  PetscCall(MPIU_Allreduce(mx.data(), gmx.data(), nslots_, MPIU_REAL, MPI_MAX, comm));
  for (PetscInt s = 0; s < nslots_; s++)
    e[s] = gmx[s] > 0.0 && std::isfinite(gmx[s]) ? std::ilogb(gmx[s]) + 1 : 0; // |term| < 2^e
  for (const Term &t : terms_) {
    if (!std::isfinite(gmx[t.slot])) continue;
    // t = round(v 2^(kBits - e)), |t| <= 2^96, split exactly into three 32-bit limbs of the sign of t. Up to 2^31
    // terms per slot then add without overflow in 64-bit integers.
    const PetscReal q  = std::nearbyint(std::ldexp(t.v, kBits - e[t.slot]));
    const PetscReal l2 = std::trunc(std::ldexp(q, -64));
    const PetscReal r  = q - std::ldexp(l2, 64);
    const PetscReal l1 = std::trunc(std::ldexp(r, -32));
    const PetscReal l0 = r - std::ldexp(l1, 32);
    limbs[3 * t.slot + 0] += (int64_t)l0;
    limbs[3 * t.slot + 1] += (int64_t)l1;
    limbs[3 * t.slot + 2] += (int64_t)l2;
  }
  PetscCallMPI(MPI_Allreduce(limbs.data(), glimbs.data(), 3 * (int)nslots_, MPI_INT64_T, MPI_SUM, comm));
  bool finite = true;
  for (PetscInt s = 0; s < nslots_; s++) finite = finite && std::isfinite(gmx[s]);
  if (!finite)
    PetscCall(
      MPIU_Allreduce(plain.data(), gplain.data(), nslots_, MPIU_REAL, MPI_SUM, comm)); // gmx is global: all ranks agree
  for (PetscInt s = 0; s < nslots_; s++) {
    if (!std::isfinite(gmx[s])) {
      out[s] = gplain[s];
      continue;
    }
    const __int128 two32 = (__int128)1 << 32;
    const __int128 total = (__int128)glimbs[3 * s + 2] * two32 * two32 + (__int128)glimbs[3 * s + 1] * two32 +
      (__int128)glimbs[3 * s];
    out[s] = std::ldexp((PetscReal)total, e[s] - kBits);
  }
  PetscFunctionReturn(0);
}
} // namespace mcsph
