#pragma once
// Built-in example guide forms, generated in code so that the workbench and
// the CLI always have something to open, and tests have exact oracles
// (a sphere's total curvature is 4π, a torus' is 0, a cap of half-angle θ
// has 2π(1 − cos θ)). Sizes are in millimetres.

#include <string>
#include <vector>

#include "core/guide_surface.h"

namespace wm {

struct ExampleGuideInfo {
  std::string name;         // "sphere", "cap", ...
  std::string description;  // one line for --help and menus
};

const std::vector<ExampleGuideInfo>& exampleGuides();
bool isExampleGuide(const std::string& name);

// `resolution` scales the triangle count (0: the example's default). Throws
// WireMeshError(Usage) for an unknown name, listing the known ones.
GuideSurface makeExampleGuide(const std::string& name, int resolution = 0);

// Shape parameters, exposed for tests that compare against closed forms.
inline constexpr double kExampleSphereRadius = 100.0;   // sphere and cap
inline constexpr double kExampleCapHalfAngle = 1.0;     // radians
inline constexpr double kExampleSaddleHalfWidth = 100.0;
inline constexpr double kExampleTorusMajor = 100.0, kExampleTorusMinor = 35.0;
inline constexpr double kExampleVaseHeight = 200.0, kExampleVaseRadius = 60.0;
inline constexpr double kExampleFacadeWidth = 400.0, kExampleFacadeHeight = 250.0;

}  // namespace wm
