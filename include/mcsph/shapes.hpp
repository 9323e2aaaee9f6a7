#pragma once
// Regions of a scene's bodies: rectangles and discs combined left to right by union (+) and difference (-), e.g. a
// ring "disc 0 0 0.04 - disc 0 0 0.03". Pure geometry (no PETSc objects); parsed from -mcsph_<body>_shape.
#include <string>
#include <vector>
#include "mcsph/vec2.hpp"

namespace mcsph {
struct Shape {
  enum Kind {
    Rectangle,
    Disc
  } kind;
  PetscReal a[4];     // rectangle x0 x1 y0 y1 (half-open [x0, x1) x [y0, y1)); disc cx cy r
  bool      subtract; // false: union with what precedes; true: difference
};

struct Region {
  std::vector<Shape> parts;

  [[nodiscard]] static bool Inside(const Shape &s, Vec2 p) noexcept
  {
    if (s.kind == Shape::Rectangle) return p.x >= s.a[0] && p.x < s.a[1] && p.y >= s.a[2] && p.y < s.a[3];
    const Vec2 d{p.x - s.a[0], p.y - s.a[1]};
    return Norm2(d) < s.a[2] * s.a[2];
  }
  [[nodiscard]] bool Contains(Vec2 p) const noexcept
  {
    bool in = false;
    for (const Shape &s : parts) in = s.subtract ? (in && !Inside(s, p)) : (in || Inside(s, p));
    return in;
  }
  // Bounding box of the added parts.
  void Bounds(PetscReal lo[2], PetscReal hi[2]) const noexcept;
};

// Parses "rectangle x0 x1 y0 y1 [+|- disc cx cy r ...]". Returns false with *err set on a syntax or range error.
bool RegionParse(const std::string &text, Region *r, std::string *err);
// The points o + (i + 1/2, j + 1/2) dx of the square lattice inside the region.
void RegionFill(const Region &r, PetscReal dx, Vec2 o, std::vector<Vec2> *x);
} // namespace mcsph
