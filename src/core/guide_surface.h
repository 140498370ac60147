#pragma once
// GuideSurface: the target ("guide form", §4) that the wire mesh approximates.
//
// A triangle mesh in an OpenMesh TriMesh (core/guide_mesh.h) with double-precision points and
// per-vertex / per-face normals, validated on construction, and the model's
// unit. Immutable once read: the weights W painted on it (§4.2.4) are the
// design's (core/guide_weights.h, held in DocumentState).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/length_unit.h"
#include "core/triangle_soup.h"

namespace wm {

class GuideMesh;  // core/guide_mesh.h: the OpenMesh TriMesh, for the few that walk it

class GuideSurface {
 public:
  GuideSurface();
  ~GuideSurface();
  GuideSurface(const GuideSurface& other);
  GuideSurface(GuideSurface&& other) noexcept;
  GuideSurface& operator=(const GuideSurface& other);
  GuideSurface& operator=(GuideSurface&& other) noexcept;

  // Validates and builds a guide from a triangle soup. `sourceName` (a file
  // path or "example:sphere") starts every message. Errors (throws
  // WireMeshError(Validation)): no vertices or no faces, NaN/Inf coordinates,
  // out-of-range indices, an edge shared by more than two faces (non-manifold),
  // neighbouring faces of opposite orientation. Repaired with a warning:
  // degenerate faces (repeated corner or zero area), duplicate faces,
  // vertices no face uses.
  static GuideSurface fromSoup(TriangleSoup soup, const std::string& sourceName,
                               std::vector<std::string>* warnings = nullptr);

  // Files: io/mesh_io.h (readGuideFile, writeGuideFile).
  TriangleSoup toSoup() const;

  bool empty() const { return faceCount_ == 0; }
  int vertexCount() const { return vertexCount_; }
  int faceCount() const { return faceCount_; }
  Vec3 position(int v) const;
  Vec3 vertexNormal(int v) const;
  Vec3 faceNormal(int f) const;
  std::array<int, 3> faceVertices(int f) const;
  // The half-edge structure (include core/guide_mesh.h to use it).
  const GuideMesh& mesh() const { return *mesh_; }
  const BoundingBox& boundingBox() const { return bbox_; }
  // Number of closed boundary loops (0 for a closed surface).
  int boundaryLoopCount() const;
  // Number of pieces: faces joined through shared vertices. A scan in two
  // pieces has χ and boundary loops of two surfaces (two discs: χ = 2 with
  // two loops, which reads like no single surface), so `info` says so.
  int componentCount() const;

  // Length unit of the coordinates (millimetres unless the file or the user
  // said otherwise); ℓ and every length of the design are in it.
  LengthUnit lengthUnit() const { return unit_; }
  std::string unit() const { return unitSymbol(unit_); }
  void setUnit(LengthUnit unit) { unit_ = unit; }
  // Whether the unit came from the file's own metadata (fromSoup with a
  // declared unit) rather than being assumed.
  bool unitDeclared() const { return unitDeclared_; }
  // Where the geometry came from: a file path or "example:NAME".
  const std::string& sourceName() const { return sourceName_; }
  void setSourceName(const std::string& name) { sourceName_ = name; }

 private:
  std::unique_ptr<GuideMesh> mesh_;  // never null; kept out of this header so OpenMesh stays out of its users
  int vertexCount_ = 0, faceCount_ = 0;
  BoundingBox bbox_;
  LengthUnit unit_ = LengthUnit::Millimetre;
  bool unitDeclared_ = false;
  std::string sourceName_;
};

// The guide with every coordinate multiplied by `factor` > 0 (a unit
// conversion or a user's scale on import), same unit, source and topology.
GuideSurface scaledGuide(const GuideSurface& guide, double factor);

}  // namespace wm
