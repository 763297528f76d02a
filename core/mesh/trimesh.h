#pragma once
// The OpenMesh mesh type used for topology queries, cleaning, remeshing and decimation.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace stylevo {

struct TriMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>;

} // namespace stylevo
