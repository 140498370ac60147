#pragma once
// The 3D net as wires, for hand-off to CAD (OBJ, PLY) and ParaView (legacy
// VTK): the live vertices (renumbered from 0) and every wire edge of a live
// cell once, as line segments — what a wire bender or a modeller needs.
// VTK and PLY also carry per vertex the mean |γ| over its live corners
// (degrees) and the parameter coordinates (i, j), and per wire its direction
// (0: along i, 1: along j). Written atomically (core/atomic_file.h).

#include <string>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

const std::vector<std::string>& netExportExtensions();  // obj, ply, vtk
bool isNetExportFile(const std::string& path);

struct NetExportInfo {
  int vertices = 0, wires = 0;
};

// Throws WireMeshError: Usage for another extension or a net without live
// cells, Io when the file cannot be written (naming it).
NetExportInfo writeNetFile(const ChebyshevNet& net, const std::string& path);

}  // namespace wm
