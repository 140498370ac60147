#include "core/guide_surface.h"

#include "core/format.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <utility>

#include <OpenMesh/Core/System/omstream.hh>

#include "core/error.h"
#include "core/guide_mesh.h"
#include "core/param_index.h"

namespace wm {
namespace {

std::string plural(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

GuideSurface::GuideSurface() : mesh_(std::make_unique<GuideMesh>()) {}
GuideSurface::~GuideSurface() = default;
GuideSurface::GuideSurface(const GuideSurface& o)
    : mesh_(std::make_unique<GuideMesh>(*o.mesh_)),
      vertexCount_(o.vertexCount_),
      faceCount_(o.faceCount_),
      bbox_(o.bbox_),
      unit_(o.unit_),
      unitDeclared_(o.unitDeclared_),
      sourceName_(o.sourceName_) {}
GuideSurface::GuideSurface(GuideSurface&& o) noexcept
    : mesh_(std::exchange(o.mesh_, std::make_unique<GuideMesh>())),
      vertexCount_(std::exchange(o.vertexCount_, 0)),
      faceCount_(std::exchange(o.faceCount_, 0)),
      bbox_(o.bbox_),
      unit_(o.unit_),
      unitDeclared_(o.unitDeclared_),
      sourceName_(std::move(o.sourceName_)) {}
GuideSurface& GuideSurface::operator=(const GuideSurface& o) {
  if (this != &o) *this = GuideSurface(o);
  return *this;
}
GuideSurface& GuideSurface::operator=(GuideSurface&& o) noexcept {
  std::swap(mesh_, o.mesh_);
  std::swap(vertexCount_, o.vertexCount_);
  std::swap(faceCount_, o.faceCount_);
  std::swap(bbox_, o.bbox_);
  std::swap(unit_, o.unit_);
  std::swap(unitDeclared_, o.unitDeclared_);
  std::swap(sourceName_, o.sourceName_);
  return *this;
}

GuideSurface GuideSurface::fromSoup(TriangleSoup soup, const std::string& sourceName,
                                    std::vector<std::string>* warnings) {
  auto fail = [&](const std::string& problem) { throwFileError(ErrorKind::Validation, sourceName, problem); };
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(sourceName + ": warning: " + w);
  };

  if (soup.vertices.empty()) fail("the mesh has no vertices");
  if (soup.faces.empty()) fail("the mesh has no faces");
  const int nv = static_cast<int>(soup.vertices.size());
  for (int v = 0; v < nv; ++v) {
    if (!isFinite(soup.vertices[v]))
      fail("vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
  }

  // Drop degenerate and duplicate faces (with a warning), reject bad indices.
  BoundingBox box;
  for (const Vec3& p : soup.vertices) box.extend(p);
  const double areaEps = 1e-14 * std::max(box.diagonal() * box.diagonal(), 1e-300);
  std::vector<std::array<int, 3>> faces;
  faces.reserve(soup.faces.size());
  std::map<std::array<int, 3>, int> seen;
  size_t degenerate = 0, duplicate = 0;
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& t = soup.faces[f];
    for (int c : t) {
      if (c < 0 || c >= nv) fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(c) +
                                 " but there are only " + std::to_string(nv));
    }
    const Vec3 n = (soup.vertices[t[1]] - soup.vertices[t[0]]).cross(soup.vertices[t[2]] - soup.vertices[t[0]]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || 0.5 * n.norm() <= areaEps) {
      ++degenerate;
      continue;
    }
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    if (!seen.emplace(key, static_cast<int>(f)).second) {
      ++duplicate;
      continue;
    }
    faces.push_back(t);
  }
  if (degenerate) warn("removed " + plural(degenerate, "degenerate face") + " (repeated corner or zero area)");
  if (duplicate) warn("removed " + plural(duplicate, "duplicate face"));
  if (faces.empty()) fail("no usable faces remain (all faces are degenerate)");

  // Edge manifoldness and consistent orientation: every undirected edge is used
  // by at most two faces, and two faces sharing it traverse it in opposite
  // directions.
  std::unordered_map<std::uint64_t, int> undirected, directed;
  undirected.reserve(faces.size() * 3);
  directed.reserve(faces.size() * 3);
  size_t nonManifold = 0, flipped = 0;
  std::string firstNonManifold, firstFlipped;
  for (const auto& t : faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (++undirected[undirectedPairKey(a, b)] == 3) {
        if (!nonManifold++) firstNonManifold = std::to_string(a) + "-" + std::to_string(b);
      }
      if (++directed[pairKey(a, b)] == 2) {
        if (!flipped++) firstFlipped = std::to_string(a) + "-" + std::to_string(b);
      }
    }
  }
  if (nonManifold)
    fail(plural(nonManifold, "non-manifold edge") + " (shared by more than two faces; first at vertices " +
         firstNonManifold + ")");
  if (flipped)
    fail(plural(flipped, "edge") + " with inconsistently oriented neighbouring faces (first at vertices " +
         firstFlipped + "); re-orient the mesh");

  // Compact away unreferenced vertices.
  std::vector<int> remap(nv, -1);
  for (const auto& t : faces)
    for (int c : t) remap[c] = 0;
  int next = 0;
  for (int v = 0; v < nv; ++v)
    if (remap[v] == 0) remap[v] = next++;
  if (next < nv) warn("removed " + plural(static_cast<size_t>(nv - next), "unreferenced vertex"));

  GuideSurface g;
  g.sourceName_ = sourceName;
  if (soup.unit) {
    g.unit_ = *soup.unit;
    g.unitDeclared_ = true;
  }
  std::vector<GuideMesh::VertexHandle> vh(next);
  for (int v = 0; v < nv; ++v) {
    if (remap[v] < 0) continue;
    const Vec3& p = soup.vertices[v];
    vh[remap[v]] = g.mesh_->add_vertex(GuideMesh::Point(p.x(), p.y(), p.z()));
    g.bbox_.extend(p);
  }
  // A face OpenMesh cannot add is our error to report (below), not a line
  // on stderr: its log is held back while the faces go in.
  static std::mutex logMutex;
  const std::lock_guard<std::mutex> quiet(logMutex);
  ::omerr().disconnect(std::cerr);
  struct Reconnect {
    ~Reconnect() { ::omerr().connect(std::cerr); }
  } reconnect;
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    auto fh = g.mesh_->add_face(vh[remap[t[0]]], vh[remap[t[1]]], vh[remap[t[2]]]);
    if (!fh.is_valid())
      fail("face " + std::to_string(f) + " makes a non-manifold vertex (two fans meet at one vertex)");
  }
  // A vertex where two fans of faces meet at a single point ("bowtie") is
  // representable but makes boundaries and curvature ambiguous there.
  size_t bowties = 0;
  for (auto v : g.mesh_->vertices()) {
    int boundaryOut = 0;
    for (auto he : g.mesh_->voh_range(v))
      if (g.mesh_->is_boundary(he)) ++boundaryOut;
    if (boundaryOut > 1) ++bowties;
  }
  if (bowties) warn(plural(bowties, "non-manifold vertex") + " where separate fans of faces touch (bowtie)");
  g.mesh_->update_normals();
  g.vertexCount_ = static_cast<int>(g.mesh_->n_vertices());
  g.faceCount_ = static_cast<int>(g.mesh_->n_faces());
  return g;
}

TriangleSoup GuideSurface::toSoup() const {
  TriangleSoup soup;
  soup.vertices.reserve(mesh_->n_vertices());
  for (int v = 0; v < vertexCount(); ++v) soup.vertices.push_back(position(v));
  soup.faces.reserve(mesh_->n_faces());
  for (int f = 0; f < faceCount(); ++f) soup.faces.push_back(faceVertices(f));
  soup.unit = unit_;
  return soup;
}

GuideSurface scaledGuide(const GuideSurface& guide, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw WireMeshError(ErrorKind::Usage, guide.sourceName() + ": a scale factor must be a positive number, not " +
                                              numberText(factor));
  TriangleSoup soup = guide.toSoup();
  for (Vec3& p : soup.vertices) p *= factor;
  soup.unit.reset();  // the unit stays what the guide had, declared or not
  GuideSurface g = GuideSurface::fromSoup(std::move(soup), guide.sourceName());
  g.setUnit(guide.lengthUnit());
  return g;
}

Vec3 GuideSurface::position(int v) const {
  const auto& p = mesh_->point(GuideMesh::VertexHandle(v));
  return Vec3(p[0], p[1], p[2]);
}

Vec3 GuideSurface::vertexNormal(int v) const {
  const auto& n = mesh_->normal(GuideMesh::VertexHandle(v));
  return Vec3(n[0], n[1], n[2]);
}

Vec3 GuideSurface::faceNormal(int f) const {
  const auto& n = mesh_->normal(GuideMesh::FaceHandle(f));
  return Vec3(n[0], n[1], n[2]);
}

std::array<int, 3> GuideSurface::faceVertices(int f) const {
  std::array<int, 3> out{};
  int k = 0;
  for (auto v : mesh_->fv_range(GuideMesh::FaceHandle(f))) out[k++] = v.idx();
  return out;
}

int GuideSurface::boundaryLoopCount() const {
  std::vector<char> visited(mesh_->n_halfedges(), 0);
  int loops = 0;
  for (auto he : mesh_->halfedges()) {
    if (!mesh_->is_boundary(he) || visited[he.idx()]) continue;
    ++loops;
    auto h = he;
    do {
      visited[h.idx()] = 1;
      h = mesh_->next_halfedge_handle(h);
    } while (h != he && !visited[h.idx()]);
  }
  return loops;
}

int GuideSurface::componentCount() const {
  // Union–find over the vertices, joined along every face.
  std::vector<int> parent(vertexCount_);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> used(vertexCount_, 0);
  for (int f = 0; f < faceCount_; ++f) {
    const auto c = faceVertices(f);
    for (int v : c) used[v] = 1;
    parent[root(c[1])] = root(c[0]);
    parent[root(c[2])] = root(c[0]);
  }
  int count = 0;
  for (int v = 0; v < vertexCount_; ++v) count += used[v] && root(v) == v;
  return count;
}

}  // namespace wm
