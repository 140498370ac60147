#pragma once
// Numbers and points as messages show them: six significant digits
// ("1.45119", "1e+308", "(0.5, -2, 3)"), never std::to_string's fixed
// notation (a 300-digit ℓ or "0.000001" for 1e-6); and numbers read from
// text the way files mean them: whole tokens, no locale (strtod follows
// the C locale, which Qt sets from the user's: "1.5" read as 1 in German).

#include <charconv>
#include <sstream>
#include <string>
#include <string_view>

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

// A whole token as a number (std::from_chars: no locale, no partial parse;
// a leading '+' allowed). False for anything else, out of range included.
inline bool parseDouble(std::string_view t, double* out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), *out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline bool parseInteger(std::string_view t, long long* out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), *out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

}  // namespace wm
