// Region parsing and lattice fill (shapes.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include "mcsph/shapes.hpp"

namespace mcsph {
void Region::Bounds(PetscReal lo[2], PetscReal hi[2]) const noexcept
{
  lo[0] = lo[1] = PETSC_MAX_REAL;
  hi[0] = hi[1] = PETSC_MIN_REAL;
  for (const Shape &s : parts) {
    if (s.subtract) continue;
    const PetscReal b[4] = {s.kind == Shape::Rectangle ? s.a[0] : s.a[0] - s.a[2],
                            s.kind == Shape::Rectangle ? s.a[1] : s.a[0] + s.a[2],
                            s.kind == Shape::Rectangle ? s.a[2] : s.a[1] - s.a[2],
                            s.kind == Shape::Rectangle ? s.a[3] : s.a[1] + s.a[2]};
    lo[0] = std::min(lo[0], b[0]);
    hi[0] = std::max(hi[0], b[1]);
    lo[1] = std::min(lo[1], b[2]);
    hi[1] = std::max(hi[1], b[3]);
  }
}

bool RegionParse(const std::string &text, Region *r, std::string *err)
{
  std::istringstream in(text);
  std::string        word;
  bool               subtract = false, expect_shape = true;
  r->parts.clear();
  while (in >> word) {
    if (!expect_shape) {
      if (word != "+" && word != "-") {
        *err = "expected + or - between shapes, got '" + word + "'";
        return false;
      }
      subtract     = word == "-";
      expect_shape = true;
      continue;
    }
    Shape s{};
    int   na;
    if (word == "rectangle") {
      s.kind = Shape::Rectangle;
      na     = 4;
    } else if (word == "disc") {
      s.kind = Shape::Disc;
      na     = 3;
    } else {
      *err = "unknown shape '" + word + "' (valid: rectangle x0 x1 y0 y1, disc cx cy r)";
      return false;
    }
    for (int k = 0; k < na; k++) {
      std::string num;
      char       *end = nullptr;
      if (!(in >> num) || (s.a[k] = std::strtod(num.c_str(), &end), !end || *end)) {
        *err = word + " needs " + std::to_string(na) + " numbers";
        return false;
      }
    }
    if (s.kind == Shape::Rectangle && !(s.a[1] > s.a[0] && s.a[3] > s.a[2])) {
      *err = "rectangle x0 x1 y0 y1 needs x1 > x0 and y1 > y0";
      return false;
    }
    if (s.kind == Shape::Disc && !(s.a[2] > 0)) {
      *err = "disc cx cy r needs r > 0";
      return false;
    }
    if (r->parts.empty() && subtract) {
      *err = "a region cannot start with a difference";
      return false;
    }
    s.subtract = subtract;
    r->parts.push_back(s);
    expect_shape = false;
  }
  if (r->parts.empty() || expect_shape) {
    *err = r->parts.empty() ? "no shape given" : "a shape must follow the last + or -";
    return false;
  }
  return true;
}

void RegionFill(const Region &r, PetscReal dx, Vec2 o, std::vector<Vec2> *x)
{
  PetscReal lo[2], hi[2];
  r.Bounds(lo, hi);
  const long i0 = (long)std::floor((lo[0] - o.x) / dx) - 1, i1 = (long)std::ceil((hi[0] - o.x) / dx) + 1;
  const long j0 = (long)std::floor((lo[1] - o.y) / dx) - 1, j1 = (long)std::ceil((hi[1] - o.y) / dx) + 1;
  for (long j = j0; j <= j1; j++)
    for (long i = i0; i <= i1; i++) {
      const Vec2 p{o.x + (i + 0.5) * dx, o.y + (j + 0.5) * dx};
      if (r.Contains(p)) x->push_back(p);
    }
}
} // namespace mcsph
