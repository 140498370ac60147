#pragma once
// GuideMesh: the guide's half-edge structure, an OpenMesh TriMesh with
// double-precision points and per-vertex / per-face normals. Only the code
// that walks the mesh (one-rings, boundaries, neighbouring faces) includes
// this; everything else sees GuideSurface's indices and positions.

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace wm {

struct GuideMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
};
class GuideMesh : public OpenMesh::TriMesh_ArrayKernelT<GuideMeshTraits> {};

}  // namespace wm
