#pragma once
// Shared fixtures for every suite: temporary files, bad-input writers and the
// example guides (closed: sphere, torus; open: cap, saddle, facade;
// cylindrical: vase).

#include <QTemporaryDir>
#include <QtTest>

#include <cstdint>
#include <fstream>
#include <limits>
#include <string>

#include "core/chebyshev_net.h"
#include "core/error.h"
#include "core/geometry.h"

// Whether this build runs under AddressSanitizer (the asan and fuzz
// presets), where compute-heavy tests on real meshes run 15× slower.
#if defined(__SANITIZE_ADDRESS__)
#define WM_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WM_UNDER_SANITIZER 1
#endif
#endif
#ifndef WM_UNDER_SANITIZER
#define WM_UNDER_SANITIZER 0
#endif

namespace wm::test {

// The signed area of the spherical triangle (a, b, c) of unit vectors (Van
// Oosterom–Strackee): an exact oracle for curvature on spheres.
// n square cells of side ℓ round a circle, `rows` high: an exact cylinder
// with period (n, 0), its cells at i = 0 … n − 1 (cell n − 1's +i neighbour
// is cell 0, which the flattened net holds a period away).
inline ChebyshevNet squareCylinder(int n, int rows, double ell = 1.0) {
  const double R = ell / (2 * std::sin(kPi / n));
  ChebyshevNet net(ell, NetTopology::Cylinder, {n, 0});
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < n; ++i) net.addVertex(Vec3(R * std::cos(2 * kPi * i / n), R * std::sin(2 * kPi * i / n), j * ell), i, j);
  auto v = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) net.addCell({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)}, i, j);
  return net;
}

inline double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

inline std::string writeText(const QTemporaryDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A binary little-endian PLY with one triangle whose second corner has a NaN
// x coordinate: parses fine, so it exercises validation rather than the parser.
inline std::string writeNanPly(const QTemporaryDir& dir, const std::string& name) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float nanv = std::numeric_limits<float>::quiet_NaN();
  const float pts[9] = {0, 0, 0, nanv, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(pts), sizeof pts);
  bytes.push_back(3);
  const std::int32_t idx[3] = {0, 1, 2};
  bytes.append(reinterpret_cast<const char*>(idx), sizeof idx);
  return writeText(dir, name, bytes);
}

// Runs f, expects a WireMeshError of `kind` whose message contains every needle.
template <class F>
std::string expectError(F&& f, ErrorKind kind, std::initializer_list<std::string> needles) {
  try {
    f();
  } catch (const WireMeshError& e) {
    const std::string msg = e.what();
    if (e.kind() != kind) {
      qWarning("wrong error kind %d for: %s", static_cast<int>(e.kind()), msg.c_str());
      return "<wrong kind>";
    }
    for (const auto& n : needles) {
      if (msg.find(n) == std::string::npos) {
        qWarning("message lacks '%s': %s", n.c_str(), msg.c_str());
        return "<missing text>";
      }
    }
    return msg;
  }
  return "<no error>";
}

#define WM_EXPECT_ERROR(expr, kind, ...)                                                  \
  do {                                                                                    \
    const std::string wm_msg_ = ::wm::test::expectError([&] { (void)(expr); }, kind, {__VA_ARGS__}); \
    QVERIFY2(wm_msg_.rfind("<", 0) != 0, wm_msg_.c_str());                                \
  } while (0)

}  // namespace wm::test
