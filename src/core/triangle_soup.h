#pragma once
// A triangle soup: what a mesh file says, before validation builds a guide
// from it (core/guide_surface.h) or after the guide is written back (io/).

#include <array>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "core/length_unit.h"

namespace wm {

struct TriangleSoup {
  std::vector<Vec3> vertices;               // positions in the file's unit
  std::vector<std::array<int, 3>> faces;    // 0-based vertex indices, CCW
  std::optional<LengthUnit> unit;           // what the file declares (core/length_unit.h: declaredUnit), if anything
};

}  // namespace wm
