#include "fabrication/fe_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/guide_surface.h"
#include "spatial/guide_bvh.h"

namespace wm {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e.empty() ? e : e.substr(1);
}

}  // namespace

NetFields computeNetFields(const ChebyshevNet& net, const GuideSurface* guide, const GuideBvh* bvh, const GuideWeights& weights) {
  NetFields f;
  f.hasGuide = guide && bvh;
  const std::vector<char> live = net.liveVertexMask();
  std::vector<int> node(net.vertexCount(), -1);
  for (int v = 0; v < net.vertexCount(); ++v)
    if (live[v]) {
      node[v] = static_cast<int>(f.vertices.size());
      f.vertices.push_back(v);
    }
  const size_t n = f.vertices.size();
  f.nodeDeviation.assign(n, 0.0);
  f.nodeWeight.assign(n, 1.0);
  if (f.hasGuide) {
#pragma omp parallel for schedule(dynamic, 256)
    for (int k = 0; k < static_cast<int>(n); ++k) {
      const SurfacePoint foot = bvh->closestPoint(net.position(f.vertices[k]));
      f.nodeDeviation[k] = foot.distance;
      f.nodeWeight[k] = foot.valid() ? weights.at(guide->faceVertices(foot.face), foot.barycentric) : 1.0;
    }
  }
  const std::vector<double> meanShear = meanAbsShearPerVertex(net);
  f.nodeShearDeg.resize(n);
  for (size_t k = 0; k < n; ++k) f.nodeShearDeg[k] = meanShear[f.vertices[k]] * 180 / kPi;
  f.nodeEdgeError.assign(n, 0.0);
  for (const WireEdge& e : net.wireEdges()) {
    const double err = net.edgeLengthError(e);
    for (int v : {e.a, e.b})
      if (node[v] >= 0) f.nodeEdgeError[node[v]] = std::max(f.nodeEdgeError[node[v]], err);
  }
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (!cell.live) continue;
    f.cells.push_back(c);
    std::array<int, 4> en{};
    for (int k = 0; k < 4; ++k) en[k] = node[cell.v[k]];
    f.elementNodes.push_back(en);
    const Vec3 p0 = net.position(cell.v[0]), p1 = net.position(cell.v[1]), p2 = net.position(cell.v[2]), p3 = net.position(cell.v[3]);
    Vec3 u = (p1 - p0) + (p2 - p3), v = (p3 - p0) + (p2 - p1);
    u = u.norm() > 0 ? Vec3(u.normalized()) : Vec3(1, 0, 0);
    v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3(0, 1, 0);
    f.wireU.push_back(u);
    f.wireV.push_back(v);
    f.elementShearDeg.push_back(90.0 - std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180 / kPi);
    double d = 0;
    for (int k = 0; k < 4; ++k) d += f.nodeDeviation[en[k]] / 4;
    f.elementDeviation.push_back(d);
  }
  return f;
}

const std::vector<std::string>& feExportExtensions() {
  static const std::vector<std::string> e{"vtu", "vtp", "inp"};
  return e;
}

bool isFeExportFile(const std::string& path) {
  const std::string e = lowerExtension(path);
  return std::find(feExportExtensions().begin(), feExportExtensions().end(), e) != feExportExtensions().end();
}

namespace {

// A VTK XML DataArray in ASCII.
void dataArray(std::ostream& o, const char* name, int components, const std::vector<double>& values) {
  o << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  for (size_t k = 0; k < values.size(); ++k) o << values[k] << ((k + 1) % (3 * components) == 0 ? '\n' : ' ');
  o << "\n        </DataArray>\n";
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

void netFieldArrays(std::ostream& o, const NetFields& f) {
  o << "      <PointData Scalars=\"shear_deg\">\n";
  dataArray(o, "shear_deg", 1, f.nodeShearDeg);
  dataArray(o, "deviation", 1, f.nodeDeviation);
  dataArray(o, "edge_error", 1, f.nodeEdgeError);
  dataArray(o, "W", 1, f.nodeWeight);
  o << "      </PointData>\n      <CellData Scalars=\"shear_deg\" Vectors=\"wire_u\">\n";
  dataArray(o, "wire_u", 3, flatten(f.wireU));
  dataArray(o, "wire_v", 3, flatten(f.wireV));
  dataArray(o, "shear_deg", 1, f.elementShearDeg);
  dataArray(o, "deviation", 1, f.elementDeviation);
  o << "      </CellData>\n";
}

void points(std::ostream& o, const std::vector<Vec3>& p) {
  o << "      <Points>\n";
  dataArray(o, "Points", 3, flatten(p));
  o << "      </Points>\n";
}

// Connectivity and offsets of quads (or triangles) for VTK XML.
void cellArrays(std::ostream& o, const std::vector<std::vector<int>>& cells, bool withTypes, int type) {
  o << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells) {
    for (int v : c) o << v << ' ';
    o << '\n';
  }
  o << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long off = 0;
  for (const auto& c : cells) o << (off += static_cast<long long>(c.size())) << '\n';
  o << "        </DataArray>\n";
  if (withTypes) {
    o << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (size_t k = 0; k < cells.size(); ++k) o << type << '\n';
    o << "        </DataArray>\n";
  }
}

std::vector<Vec3> nodePositions(const ChebyshevNet& net, const NetFields& f) {
  std::vector<Vec3> p;
  p.reserve(f.vertices.size());
  for (int v : f.vertices) p.push_back(net.position(v));
  return p;
}

std::vector<std::vector<int>> quads(const NetFields& f) {
  std::vector<std::vector<int>> q;
  q.reserve(f.elementNodes.size());
  for (const auto& e : f.elementNodes) q.push_back({e[0], e[1], e[2], e[3]});
  return q;
}

std::string vtu(const ChebyshevNet& net, const NetFields& f) {
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << f.vertices.size() << "\" NumberOfCells=\"" << f.cells.size() << "\">\n";
  netFieldArrays(o, f);
  points(o, nodePositions(net, f));
  o << "      <Cells>\n";
  cellArrays(o, quads(f), true, 9);  // VTK_QUAD
  o << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

std::string vtp(const std::vector<Vec3>& pts, const std::vector<std::vector<int>>& polys, const std::string& fields) {
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <PolyData>\n    <Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\""
    << polys.size() << "\">\n"
    << fields;
  points(o, pts);
  o << "      <Polys>\n";
  cellArrays(o, polys, false, 0);
  o << "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return o.str();
}

std::string netVtp(const ChebyshevNet& net, const NetFields& f) {
  std::ostringstream fields;
  fields.precision(17);
  netFieldArrays(fields, f);
  return vtp(nodePositions(net, f), quads(f), fields.str());
}

std::string guideVtp(const GuideSurface& g, const GuideWeights& weights) {
  std::vector<Vec3> pts;
  std::vector<double> w, nrm;
  for (int v = 0; v < g.vertexCount(); ++v) {
    pts.push_back(g.position(v));
    w.push_back(weights.at(v));
    const Vec3 n = g.vertexNormal(v);
    nrm.insert(nrm.end(), {n.x(), n.y(), n.z()});
  }
  std::vector<std::vector<int>> tris;
  for (int t = 0; t < g.faceCount(); ++t) {
    const auto c = g.faceVertices(t);
    tris.push_back({c[0], c[1], c[2]});
  }
  std::ostringstream fields;
  fields.precision(17);
  fields << "      <PointData Scalars=\"W\" Normals=\"Normals\">\n";
  dataArray(fields, "W", 1, w);
  dataArray(fields, "Normals", 3, nrm);
  fields << "      </PointData>\n";
  return vtp(pts, tris, fields.str());
}

std::string abaqus(const ChebyshevNet& net, const NetFields& f, LengthUnit unit) {
  std::ostringstream o;
  o.precision(12);
  o << "*HEADING\nWireMesh Workbench net: " << f.vertices.size() << " nodes, " << f.cells.size()
    << " S4 elements, lengths in " << unitSymbol(unit) << ", wire pitch " << net.edgeLength() << "\n"
    << "** An include-ready part: the nodes, the elements in ELSET=NET and the wire\n"
    << "** directions as ORIENTATION=WIRES. Reference them from your model, e.g.\n"
    << "**   *SHELL SECTION, ELSET=NET, MATERIAL=<your wire mesh>, ORIENTATION=WIRES\n"
    << "*NODE, NSET=NET_NODES\n";
  for (size_t k = 0; k < f.vertices.size(); ++k) {
    const Vec3 p = net.position(f.vertices[k]);
    o << k + 1 << ", " << p.x() << ", " << p.y() << ", " << p.z() << "\n";
  }
  o << "*ELEMENT, TYPE=S4, ELSET=NET\n";
  for (size_t e = 0; e < f.elementNodes.size(); ++e) {
    const auto& n = f.elementNodes[e];
    o << e + 1 << ", " << n[0] + 1 << ", " << n[1] + 1 << ", " << n[2] + 1 << ", " << n[3] + 1 << "\n";
  }
  // Per element: local 1 along the i-wires, the 1–2 plane through the j-wires.
  o << "*DISTRIBUTION TABLE, NAME=WIRE_AXES\nCOORD3D, COORD3D\n"
    << "*DISTRIBUTION, NAME=WIRE_DIRECTIONS, LOCATION=ELEMENT, TABLE=WIRE_AXES\n"
    << ", 1., 0., 0., 0., 1., 0.\n";
  for (size_t e = 0; e < f.cells.size(); ++e) {
    const Vec3 &u = f.wireU[e], &v = f.wireV[e];
    o << e + 1 << ", " << u.x() << ", " << u.y() << ", " << u.z() << ", " << v.x() << ", " << v.y() << ", " << v.z() << "\n";
  }
  o << "*ORIENTATION, NAME=WIRES, DEFINITION=COORDINATES\nWIRE_DIRECTIONS\n3, 0.\n";
  // The wires are not orthogonal: both directions and the shear per element,
  // for a fabric material or a script (Abaqus skips "**" lines).
  o << "** WIRES: element, u_x, u_y, u_z, v_x, v_y, v_z, shear_deg, deviation\n";
  for (size_t e = 0; e < f.cells.size(); ++e) {
    const Vec3 &u = f.wireU[e], &v = f.wireV[e];
    o << "** WIRE " << e + 1 << ", " << u.x() << ", " << u.y() << ", " << u.z() << ", " << v.x() << ", " << v.y() << ", " << v.z()
      << ", " << f.elementShearDeg[e] << ", " << f.elementDeviation[e] << "\n";
  }
  return o.str();
}

}  // namespace

FeExportInfo writeFeFile(const ChebyshevNet& net, const GuideSurface* guide, const GuideBvh* bvh, const GuideWeights& weights,
                         LengthUnit unit, const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (!isFeExportFile(path))
    throw WireMeshError(ErrorKind::Usage, path + ": an FE export is .vtu, .vtp or .inp, not '." + ext + "'");
  if (net.liveCellCount() == 0) throw WireMeshError(ErrorKind::Usage, path + ": the net has no live cells to export");
  const NetFields f = computeNetFields(net, guide, bvh, weights);
  FeExportInfo info;
  info.nodes = static_cast<int>(f.vertices.size());
  info.elements = static_cast<int>(f.cells.size());
  if (ext == "vtu") {
    writeFileAtomically(path, vtu(net, f));
  } else if (ext == "inp") {
    writeFileAtomically(path, abaqus(net, f, unit));
  } else {
    writeFileAtomically(path, netVtp(net, f));
    if (guide) {
      const std::filesystem::path p(path);
      const std::string g = (p.parent_path() / (p.stem().string() + "-guide.vtp")).string();
      writeFileAtomically(g, guideVtp(*guide, weights));
      info.files.push_back(g);
    }
  }
  info.files.insert(info.files.begin(), path);
  return info;
}

}  // namespace wm
