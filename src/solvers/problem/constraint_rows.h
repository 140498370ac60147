#pragma once
// The constraint rows of §4.2.4 at positions x, with their gradients, for
// the second-order stages that move a net onto them (the constraint polish,
// the Newton refinement):
//
//   edge (i, j):       c = ‖xi − xj‖ − ℓ
//   corner (i, j, k):  h = ℓ(|cos θ| − sin γ*),  θ = ∠(xi − xj, xk − xj)
//   contact (up to 4): h = δ − d, d the distance of a vertex to a triangle
//                      or of two wire segments (WireSeparation::contactRows)
//
// |π/2 − θ| ≤ γ* ⟺ |cos θ| ≤ sin γ*, so h ≤ 0 is the shear limit at γ*;
// the ℓ makes both rows lengths, so one tolerance and one penalty fit both.

#include <array>
#include <cmath>
#include <vector>

#include "core/geometry.h"

namespace wm {

struct ConstraintRow {
  std::array<int, 4> vertex{};  // net vertices (the first `count`: 2 an edge, 3 a corner, 4 a contact)
  std::array<Vec3, 4> grad{};   // ∂row/∂x_vertex
  int count = 0;
  double value = 0;             // c or h
};

// A zero-length edge has a zero gradient.
inline ConstraintRow edgeRow(const std::array<int, 2>& e, const std::vector<Vec3>& x, double ell) {
  ConstraintRow r;
  const Vec3 d = x[e[0]] - x[e[1]];
  const double len = d.norm();
  r.count = 2;
  r.vertex = {e[0], e[1], 0, 0};
  r.value = len - ell;
  if (len > 0) r.grad = {d / len, -d / len, Vec3::Zero()};
  return r;
}

// A corner with a zero-length side is never active (value −ℓ, zero gradient).
inline ConstraintRow cornerRow(const std::array<int, 3>& c, const std::vector<Vec3>& x, double ell, double sinLimit) {
  ConstraintRow r;
  r.count = 3;
  r.vertex = {c[0], c[1], c[2], 0};
  const Vec3 a = x[c[0]] - x[c[1]], b = x[c[2]] - x[c[1]];
  const double la = a.norm(), lb = b.norm();
  if (!(la > 0 && lb > 0)) {
    r.value = -ell;
    return r;
  }
  // f = cos θ; ∂f/∂a = b/(|a||b|) − f a/|a|², ∂f/∂b likewise; ∂|f| = sign(f) ∂f.
  const double f = a.dot(b) / (la * lb);
  const double s = f >= 0 ? 1.0 : -1.0;
  const Vec3 fa = b / (la * lb) - f * a / (la * la), fb = a / (la * lb) - f * b / (lb * lb);
  r.value = ell * (std::abs(f) - sinLimit);
  r.grad = {s * ell * fa, -s * ell * (fa + fb), s * ell * fb};
  return r;
}

}  // namespace wm
