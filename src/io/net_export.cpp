#include "io/net_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/format.h"

namespace wm {
namespace {

std::string extensionOf(const std::string& path) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && slash > dot)) return {};
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace

const std::vector<std::string>& netExportExtensions() {
  static const std::vector<std::string> e = {"obj", "ply", "vtk"};
  return e;
}

bool isNetExportFile(const std::string& path) {
  const std::string e = extensionOf(path);
  return std::find(netExportExtensions().begin(), netExportExtensions().end(), e) != netExportExtensions().end();
}

NetExportInfo writeNetFile(const ChebyshevNet& net, const std::string& path) {
  const std::string ext = extensionOf(path);
  if (!isNetExportFile(path)) throw WireMeshError(ErrorKind::Usage, path + ": the net is written as .obj, .ply or .vtk");
  const std::vector<char> live = net.liveVertexMask();
  std::vector<int> index(net.vertexCount(), -1);
  std::vector<int> kept;
  for (int v = 0; v < net.vertexCount(); ++v)
    if (live[v]) index[v] = static_cast<int>(kept.size()), kept.push_back(v);
  if (kept.empty()) throw WireMeshError(ErrorKind::Usage, path + ": the net has no live cells to export");
  const std::vector<WireEdge> wires = net.wireEdges();
  const std::vector<double> shear = meanAbsShearPerVertex(net);
  std::ostringstream o;
  o.precision(17);  // positions round-trip exactly
  const std::string ell = numberText(net.edgeLength());
  const double deg = 180 / kPi;
  if (ext == "obj") {
    o << "# WireMesh Workbench net: " << kept.size() << " vertices, " << wires.size() << " wires, edge length " << ell << "\n";
    for (int v : kept) {
      const Vec3 p = net.position(v);
      o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    for (const WireEdge& w : wires) o << "l " << index[w.a] + 1 << " " << index[w.b] + 1 << "\n";
  } else if (ext == "ply") {
    o << "ply\nformat ascii 1.0\ncomment WireMesh Workbench net, edge length " << ell << "\nelement vertex "
      << kept.size() << "\nproperty double x\nproperty double y\nproperty double z\nproperty double shear_deg\n"
      << "property int i\nproperty int j\nelement edge " << wires.size()
      << "\nproperty int vertex1\nproperty int vertex2\nproperty uchar direction\nend_header\n";
    for (int v : kept) {
      const Vec3 p = net.position(v);
      o << p.x() << " " << p.y() << " " << p.z() << " " << shear[v] * deg << " " << net.vertex(v).i << " " << net.vertex(v).j << "\n";
    }
    for (const WireEdge& w : wires)
      o << index[w.a] << " " << index[w.b] << " " << (w.direction == WireDirection::AlongI ? 0 : 1) << "\n";
  } else {
    o << "# vtk DataFile Version 3.0\nWireMesh Workbench net, edge length " << ell << "\nASCII\nDATASET POLYDATA\n"
      << "POINTS " << kept.size() << " double\n";
    for (int v : kept) {
      const Vec3 p = net.position(v);
      o << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    o << "LINES " << wires.size() << " " << 3 * wires.size() << "\n";
    for (const WireEdge& w : wires) o << "2 " << index[w.a] << " " << index[w.b] << "\n";
    o << "POINT_DATA " << kept.size() << "\nSCALARS shear_deg double 1\nLOOKUP_TABLE default\n";
    for (int v : kept) o << shear[v] * deg << "\n";
    o << "FIELD parameters 1\nij 2 " << kept.size() << " int\n";
    for (int v : kept) o << net.vertex(v).i << " " << net.vertex(v).j << "\n";
    o << "CELL_DATA " << wires.size() << "\nSCALARS direction int 1\nLOOKUP_TABLE default\n";
    for (const WireEdge& w : wires) o << (w.direction == WireDirection::AlongI ? 0 : 1) << "\n";
  }
  writeFileAtomically(path, o.str());
  return {static_cast<int>(kept.size()), static_cast<int>(wires.size())};
}

}  // namespace wm
