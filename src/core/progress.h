#pragma once
// Progress reporting for long computations (MeshLab's rule: algorithms never
// touch the GUI). The callback receives the fraction done in [0, 1] and
// returns false to cancel; the algorithm then throws WireMeshError(Cancelled).

#include <functional>

namespace wm {

using ProgressCallback = std::function<bool(double fraction)>;

}  // namespace wm
