#pragma once
// The optimized net handed to a finite-element model and to ParaView. Each
// live cell is a four-node shell element whose two wire directions, shear
// and distance from the guide are what a draping-aware FE model needs (the
// fibre directions per element, as CATIA Composites or KinDrape hand off):
//
//   .vtu  VTK XML unstructured grid of quads (ParaView), cell and point fields
//   .vtp  VTK XML poly data of the same quads, the same fields; the guide with
//         its painted W beside it as <stem>-guide.vtp
//   .inp  Abaqus input: *NODE, *ELEMENT TYPE=S4 in ELSET=NET, and the local
//         wire directions as *DISTRIBUTION per element behind *ORIENTATION
//         WIRES (local 1 = the i-wires, the 1–2 plane holds the j-wires); the
//         second wire direction and the shear per element follow as comment
//         lines ("** WIRE …"), which Abaqus ignores and scripts read.
//
// Lengths are in the guide's unit; angles in degrees. Written atomically.

#include <string>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_weights.h"
#include "core/length_unit.h"

namespace wm {

class GuideSurface;
class GuideBvh;

// Per live cell and per live vertex of a net, in the order the files use.
struct NetFields {
  std::vector<int> vertices;   // live vertices of the net (file node k is vertices[k])
  std::vector<int> cells;      // live cells (file element k is cells[k])
  std::vector<std::array<int, 4>> elementNodes;  // file node indices of each element, (i,j) (i+1,j) (i+1,j+1) (i,j+1)
  // Per element: the unit wire directions along i and along j (the mean of
  // the cell's two opposite sides), the shear γ = 90° − ∠(u, v) in degrees,
  // and the mean distance of its corners from the guide.
  std::vector<Vec3> wireU, wireV;
  std::vector<double> elementShearDeg, elementDeviation;
  // Per node: the mean |γ| over its live corners (degrees), the distance
  // from the guide, the largest relative error |e − ℓ|/ℓ of its wires, and W
  // at its closest guide point (1 where nothing is painted).
  std::vector<double> nodeShearDeg, nodeDeviation, nodeEdgeError, nodeWeight;
  bool hasGuide = false;  // deviations and W are measured (else 0 and 1)
};

// `guide` and its `bvh` may be null (no guide): deviations are then 0 and W 1.
NetFields computeNetFields(const ChebyshevNet& net, const GuideSurface* guide, const GuideBvh* bvh, const GuideWeights& weights);

const std::vector<std::string>& feExportExtensions();  // vtu, vtp, inp
bool isFeExportFile(const std::string& path);

struct FeExportInfo {
  int nodes = 0, elements = 0;
  std::vector<std::string> files;  // what was written
};

// Writes `path` by its extension (and, for .vtp with a guide, the guide
// beside it). Throws WireMeshError: Usage for another extension or a net
// without live cells, Io when a file cannot be written (naming it).
FeExportInfo writeFeFile(const ChebyshevNet& net, const GuideSurface* guide, const GuideBvh* bvh, const GuideWeights& weights,
                         LengthUnit unit, const std::string& path);

}  // namespace wm
