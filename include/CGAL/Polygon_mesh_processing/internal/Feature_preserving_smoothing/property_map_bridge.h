// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copies between the user's property maps and the flat arrays of the kernels, for the
// public building blocks. `FaceNeighborhoods` is a `Face_neighborhoods` (any type with
// its `size()`, `face(i)` and `neighbors(i)`).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_PROPERTY_MAP_BRIDGE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_PROPERTY_MAP_BRIDGE_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/property_map/property_map.hpp>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The normals of the faces of `neighborhoods`, normalised (zero if null).
template <typename FaceNeighborhoods, typename FaceNormalMap>
std::vector<Vec3> read_face_normals(const FaceNeighborhoods& neighborhoods,
                                    FaceNormalMap face_normals)
{
  std::vector<Vec3> normals(neighborhoods.size());
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    normals[i] = normalized_or_zero(to_vec3(get(face_normals, neighborhoods.face(i))), 0.0);
  return normals;
}

// The current geometry (normal, area, centroid) of the faces of `neighborhoods`.
template <typename FaceNeighborhoods, typename TriangleMesh, typename VertexPointMap>
Face_geometry read_face_geometry(const FaceNeighborhoods& neighborhoods,
                                 const TriangleMesh& tmesh, VertexPointMap vpm)
{
  Face_geometry geometry;
  geometry.resize(neighborhoods.size());
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
  {
    Vec3 p[3];
    int k = 0;
    for(auto v : vertices_around_face(halfedge(neighborhoods.face(i), tmesh), tmesh))
      p[k++] = to_vec3(get(vpm, v));
    triangle_geometry(p[0], p[1], p[2], geometry.normals[i], geometry.areas[i], geometry.centroids[i]);
  }
  return geometry;
}

// Writes `values[i]` for the face numbered i, as the value type of `output`.
template <typename FaceNeighborhoods, typename OutputMap>
void write_face_vectors(const FaceNeighborhoods& neighborhoods,
                        const std::vector<Vec3>& values, OutputMap output)
{
  using Vector = typename boost::property_traits<OutputMap>::value_type;
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    put(output, neighborhoods.face(i), Vector(values[i].x, values[i].y, values[i].z));
}

// Runs `kernel(i, neighbors of i, normals)` for every face i over the normals read from
// `face_normals`, and writes the results into `output`.
template <typename FaceNeighborhoods, typename FaceNormalMap, typename OutputMap, typename Kernel>
void filter_each_face(const FaceNeighborhoods& neighborhoods, FaceNormalMap face_normals,
                      OutputMap output, const Kernel& kernel)
{
  const std::vector<Vec3> normals = read_face_normals(neighborhoods, face_normals);
  std::vector<Vec3> result(neighborhoods.size());
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    result[i] = kernel(i, neighborhoods.neighbors(i), normals);
  write_face_vectors(neighborhoods, result, output);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
