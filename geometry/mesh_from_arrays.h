#pragma once
// Flat mesh arrays (geometry/mesh_arrays.h) back into an OpenMesh mesh: how a mesh handed over as
// plain arrays (the MeshLab plugin's layers) becomes one meshinv can project onto or write.
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"

namespace meshinv {

// The mesh of `arrays` (the inverse of extract_mesh_arrays, up to where each face's corners
// start): one vertex per row of `vertices`, faces in order, each corner's UV on the halfedge
// pointing to its vertex; normals computed. Throws meshinv::Error naming the face for an index
// out of range or a face that would make the mesh non-manifold.
Mesh mesh_from_arrays(const MeshArrays& arrays);

}  // namespace meshinv
