#include "design/example_guides.h"

#include <cmath>
#include <functional>

#include "core/error.h"

namespace wm {
namespace {

// Triangulates a parametric patch f(s, t), s ∈ [0,1] (ns steps), t ∈ [0,1]
// (nt steps). periodicS glues s = 0 to s = 1; a pole (all points equal) at
// t = 0 or t = 1 is collapsed into one vertex so the mesh stays manifold.
struct PatchSpec {
  int ns, nt;
  bool periodicS = false;
  bool periodicT = false;
  bool poleAtT0 = false;
  bool poleAtT1 = false;
};

TriangleSoup triangulatePatch(const PatchSpec& spec, const std::function<Vec3(double, double)>& f) {
  TriangleSoup soup;
  const int cols = spec.periodicS ? spec.ns : spec.ns + 1;
  const int rows = spec.periodicT ? spec.nt : spec.nt + 1;
  std::vector<int> id(static_cast<size_t>(cols) * rows, -1);
  int pole0 = -1, pole1 = -1;
  if (spec.poleAtT0) {
    pole0 = static_cast<int>(soup.vertices.size());
    soup.vertices.push_back(f(0, 0));
  }
  if (spec.poleAtT1) {
    pole1 = static_cast<int>(soup.vertices.size());
    soup.vertices.push_back(f(0, 1));
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (r == 0 && spec.poleAtT0) {
        id[r * cols + c] = pole0;
      } else if (r == spec.nt && spec.poleAtT1) {
        id[r * cols + c] = pole1;
      } else {
        id[r * cols + c] = static_cast<int>(soup.vertices.size());
        soup.vertices.push_back(f(static_cast<double>(c) / spec.ns, static_cast<double>(r) / spec.nt));
      }
    }
  }
  auto at = [&](int c, int r) { return id[(r % rows) * cols + (c % cols)]; };
  for (int r = 0; r < spec.nt; ++r) {
    for (int c = 0; c < spec.ns; ++c) {
      const int a = at(c, r), b = at(c + 1, r), d = at(c, r + 1), e = at(c + 1, r + 1);
      // Alternate the diagonal so the triangulation has no preferred direction.
      const bool flip = ((r + c) % 2) == 1;
      const std::array<std::array<int, 3>, 2> tris =
          flip ? std::array<std::array<int, 3>, 2>{{{a, b, d}, {b, e, d}}}
               : std::array<std::array<int, 3>, 2>{{{a, b, e}, {a, e, d}}};
      for (const auto& t : tris) {
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) soup.faces.push_back(t);
      }
    }
  }
  return soup;
}

Vec3 sphericalPoint(double radius, double theta, double phi) {
  return radius * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

}  // namespace

const std::vector<ExampleGuideInfo>& exampleGuides() {
  static const std::vector<ExampleGuideInfo> list = {
      {"sphere", "closed sphere of radius 100 mm (total curvature 4π)"},
      {"cap", "spherical cap of radius 100 mm and half-angle 1 rad"},
      {"saddle", "saddle z = (x² − y²)/(2·150 mm) over a 200 mm square"},
      {"torus", "torus with radii 100 mm and 35 mm (total curvature 0)"},
      {"vase", "open vase (cylinder of varying radius), height 200 mm"},
      {"facade", "wavy 400 × 250 mm facade panel with bumps"},
  };
  return list;
}

bool isExampleGuide(const std::string& name) {
  for (const auto& e : exampleGuides())
    if (e.name == name) return true;
  return false;
}

GuideSurface makeExampleGuide(const std::string& name, int resolution) {
  const std::string source = "example:" + name;
  auto res = [&](int dflt) { return resolution > 0 ? resolution : dflt; };
  TriangleSoup soup;
  if (name == "sphere") {
    const int n = res(48);
    // θ runs from the south pole (t = 0) to the north pole so that faces face outward.
    soup = triangulatePatch({2 * n, n, true, false, true, true}, [](double s, double t) {
      return sphericalPoint(kExampleSphereRadius, kPi * (1 - t), 2 * kPi * s);
    });
  } else if (name == "cap") {
    const int n = res(32);
    // Rim at t = 0, pole at t = 1: outward-facing triangles.
    soup = triangulatePatch({4 * n, n, true, false, false, true}, [](double s, double t) {
      return sphericalPoint(kExampleSphereRadius, kExampleCapHalfAngle * (1 - t), 2 * kPi * s);
    });
  } else if (name == "saddle") {
    const int n = res(48);
    const double h = kExampleSaddleHalfWidth, r = 150.0;
    soup = triangulatePatch({n, n}, [h, r](double s, double t) {
      const double x = (2 * s - 1) * h, y = (2 * t - 1) * h;
      return Vec3(x, y, (x * x - y * y) / (2 * r));
    });
  } else if (name == "torus") {
    const int n = res(32);
    soup = triangulatePatch({2 * n, n, true, true}, [](double s, double t) {
      const double u = 2 * kPi * s, v = 2 * kPi * t;
      const double rr = kExampleTorusMajor + kExampleTorusMinor * std::cos(v);
      return Vec3(rr * std::cos(u), rr * std::sin(u), kExampleTorusMinor * std::sin(v));
    });
  } else if (name == "vase") {
    const int n = res(32);
    soup = triangulatePatch({2 * n, n, true, false}, [](double s, double t) {
      const double z = kExampleVaseHeight * t;
      const double r = kExampleVaseRadius * (1.0 + 0.25 * std::sin(1.5 * kPi * t) - 0.1 * t);
      return Vec3(r * std::cos(2 * kPi * s), r * std::sin(2 * kPi * s), z);
    });
  } else if (name == "facade") {
    const int n = res(40);
    const double w = kExampleFacadeWidth, h = kExampleFacadeHeight;
    soup = triangulatePatch({(8 * n) / 5, n}, [w, h](double s, double t) {
      const double x = s * w, y = t * h;
      // A gentle wave plus three Gaussian bumps of different heights and widths.
      double z = 12.0 * std::sin(2 * kPi * x / w) * std::sin(kPi * y / h);
      const double bumps[3][4] = {{0.25, 0.55, 45, 40}, {0.6, 0.35, 35, 55}, {0.8, 0.7, -30, 35}};
      for (const auto& b : bumps) {
        const double dx = x - b[0] * w, dy = y - b[1] * h;
        z += b[2] * std::exp(-(dx * dx + dy * dy) / (2 * b[3] * b[3]));
      }
      return Vec3(x, y, z);
    });
  } else {
    std::string known;
    for (const auto& e : exampleGuides()) known += (known.empty() ? "" : ", ") + e.name;
    throw WireMeshError(ErrorKind::Usage, "unknown example '" + name + "' (known: " + known + ")");
  }
  return GuideSurface::fromSoup(std::move(soup), source);
}

}  // namespace wm
