#pragma once
// Numbers and points as messages show them: six significant digits
// ("1.45119", "1e+308", "(0.5, -2, 3)"), never std::to_string's fixed
// notation (a 300-digit ℓ or "0.000001" for 1e-6).

#include <sstream>
#include <string>

#include "core/geometry.h"

namespace wm {

inline std::string numberText(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

inline std::string pointText(const Vec3& p) {
  return "(" + numberText(p.x()) + ", " + numberText(p.y()) + ", " + numberText(p.z()) + ")";
}

}  // namespace wm
