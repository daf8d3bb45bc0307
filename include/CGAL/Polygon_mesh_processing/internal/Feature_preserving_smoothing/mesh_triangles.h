// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a call of feature_preserving_smoothing() may take the path of
// triangle_arrays.h, and the triangles of the mesh for it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_MESH_TRIANGLES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_MESH_TRIANGLES_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/triangle_arrays.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// Whether `faces` holds every face of `tmesh` once and each is a triangle.
template <typename FaceRange, typename TriangleMesh, typename FaceIndexMap>
bool is_every_triangle_once(const FaceRange& faces, const TriangleMesh& tmesh, FaceIndexMap fim)
{
  std::vector<unsigned char> seen(num_faces(tmesh), 0);
  std::size_t count = 0;
  for(auto f : faces)
  {
    const std::size_t i = get(fim, f);
    if(i >= seen.size() || seen[i] || degree(f, tmesh) != 3)
      return false;
    seen[i] = 1;
    ++count;
  }
  return count == seen.size();
}

// Whether the faces around every vertex of `tmesh` form the one fan that turning around
// it reaches: counted over all vertices, the faces met equal the corners of the faces.
template <typename TriangleMesh>
bool has_one_fan_per_vertex(const TriangleMesh& tmesh)
{
  std::size_t met = 0;
  for(auto v : vertices(tmesh))
  {
    const auto h = halfedge(v, tmesh);
    if(h == boost::graph_traits<TriangleMesh>::null_halfedge())
      continue;
    for(auto g : halfedges_around_target(h, tmesh))
      met += is_border(g, tmesh) ? 0 : 1;
  }
  return met == 3 * std::size_t(num_faces(tmesh));
}

template <typename TriangleMesh, typename EdgeIsConstrainedMap>
bool has_constrained_edge(const TriangleMesh& tmesh, EdgeIsConstrainedMap ecm)
{
  for(auto e : edges(tmesh))
    if(get(ecm, e))
      return true;
  return false;
}

template <typename TriangleMesh, typename Key>
bool has_constrained_edge(const TriangleMesh&, Static_boolean_property_map<Key, false>)
{
  return false;
}

// The triangles of `faces` in their order, their corners numbered by `vim`, when the
// path of triangle_arrays.h gives the result of the halfedge path: `faces` are all
// the faces of `tmesh`, triangles, each vertex has one fan and no edge is constrained.
// Else an empty optional.
template <typename FaceRange, typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap,
          typename EdgeIsConstrainedMap, typename VertexIndexMap, typename FaceIndexMap>
std::optional<Triangle_input> whole_mesh_triangles(const FaceRange& faces, const TriangleMesh& tmesh,
                                                   VertexPointMap vpm, VertexIsConstrainedMap vcm,
                                                   EdgeIsConstrainedMap ecm, VertexIndexMap vim, FaceIndexMap fim)
{
  if(!is_every_triangle_once(faces, tmesh, fim) || has_constrained_edge(tmesh, ecm) || !has_one_fan_per_vertex(tmesh))
    return std::nullopt;
  // a mesh with removed elements may number its vertices beyond num_vertices()
  std::size_t vertex_index_bound = 0;
  for(auto v : vertices(tmesh))
    vertex_index_bound = (std::max)(vertex_index_bound, std::size_t(get(vim, v)) + 1);
  Triangle_input input;
  input.points.resize(vertex_index_bound);
  input.is_constrained.resize(vertex_index_bound);
  for(auto v : vertices(tmesh))
  {
    input.points[get(vim, v)] = to_vec3(get(vpm, v));
    input.is_constrained[get(vim, v)] = get(vcm, v) ? 1 : 0;
  }
  for(auto f : faces)
  {
    Triangle tri;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, tmesh), tmesh))
      tri[k++] = Index(get(vim, v));
    input.triangles.push_back(tri);
  }
  return input;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
