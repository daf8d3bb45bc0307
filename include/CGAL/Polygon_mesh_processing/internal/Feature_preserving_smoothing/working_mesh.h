// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_WORKING_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_WORKING_MESH_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_fans.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The triangles being smoothed as flat arrays: the mesh data structure is read once
// into them and written once at the end; every iteration works on these arrays.
struct Working_arrays
{
  std::vector<Triangle> triangles;           // local face -> its three local vertices
  Vec3 origin;                               // positions are relative to this point of the mesh
  std::vector<Vec3> positions;               // local vertex -> position - origin
  std::vector<unsigned char> is_fixed;       // constrained, or touching a face outside the set
  Compressed_rows vertex_faces;              // local vertex -> its local faces
  double mean_edge_length = 0;               // over the distinct edges of the set
};

// The working arrays of faces of a mesh, and the mesh vertex of each local vertex.
template <typename TriangleMesh>
struct Working_mesh : Working_arrays
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  std::vector<vertex_descriptor> vertices;   // local vertex -> mesh vertex
};

// The faces around each vertex, in increasing order, by a counting sort of the corners
// of `triangles` on their vertex: count, prefix sums, then place.
inline Compressed_rows incident_faces(const std::vector<Triangle>& triangles, std::size_t number_of_vertices)
{
  std::vector<std::size_t> offsets(number_of_vertices + 1, 0);
  for(const Triangle& t : triangles)
    for(Index v : t)
      ++offsets[v + 1];
  for(std::size_t v = 0; v < number_of_vertices; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<Index> items(offsets.back());
  std::vector<std::size_t> next(offsets.begin(), offsets.end() - 1);
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(Index v : triangles[t])
      items[next[v]++] = Index(t);
  return Compressed_rows(std::move(offsets), std::move(items));
}

// Per vertex, 1 when it lies on a border: on an edge that only one of `triangles` has
// (the rim of an open patch, a hole). Such an edge (v, w) makes w a corner of one face
// around v only; an inner edge makes it a corner of two, a non-manifold one of three or
// more (no border).
template <typename ConcurrencyTag>
std::vector<unsigned char> border_vertices(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces)
{
  std::vector<unsigned char> on_border(vertex_faces.number_of_rows(), 0);
  parallel_for<ConcurrencyTag>(on_border.size(), [&](std::size_t first, std::size_t last) {
    std::vector<Index> corners;
    for(std::size_t v = first; v < last; ++v)
    {
      corners.clear();
      for(Index t : vertex_faces.row(v))
        for(Index w : triangles[t])
          if(w != Index(v))
            corners.push_back(w);
      std::sort(corners.begin(), corners.end());
      for(std::size_t k = 0; k < corners.size() && !on_border[v];)
      {
        const std::size_t run = std::size_t(std::upper_bound(corners.begin() + k, corners.end(), corners[k]) -
                                            (corners.begin() + k));
        on_border[v] = run == 1 ? 1 : 0;
        k += run;
      }
    }
  });
  return on_border;
}

// The mean length of the distinct edges of the triangles `faces`: an edge
// shared by two faces of the set is counted from the face with the smaller number.
template <typename TriangleMesh, typename FaceList, typename FacePosition>
double mean_edge_length(const TriangleMesh& tmesh, const Working_mesh<TriangleMesh>& wm,
                        const FaceList& faces, const FacePosition& face_position)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t t = 0; t < faces.size(); ++t)
  {
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(faces[t], tmesh), tmesh))
    {
      const auto opp = opposite(h, tmesh);
      const std::size_t other = is_border(opp, tmesh) ? no_index : face_position(face(opp, tmesh));
      const Vec3& a = wm.positions[wm.triangles[t][k]];
      const Vec3& b = wm.positions[wm.triangles[t][(k + 2) % 3]]; // source of h
      if(other == no_index || other > t)
      {
        sum += length(a - b);
        ++count;
      }
      ++k;
    }
  }
  return count == 0 ? 0.0 : sum / double(count);
}

// Reads the triangles `faces` (all of degree three) out of `tmesh`. A vertex is fixed
// when `vcm` says so or when it has a face outside the set.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap,
          typename VertexIndexMap, typename FaceIndexMap>
Working_mesh<TriangleMesh>
make_working_mesh(const TriangleMesh& tmesh,
                  const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces,
                  VertexPointMap vpm, VertexIsConstrainedMap vcm, VertexIndexMap vim, FaceIndexMap fim)
{
  Working_mesh<TriangleMesh> wm;
  const std::vector<std::size_t> face_position_of = positions_in_list(tmesh, fim, faces);
  auto face_position = [&](auto f) { return face_position_of[get(fim, f)]; };

  std::size_t vertex_index_bound = 0;
  for(auto v : vertices(tmesh))
    vertex_index_bound = (std::max)(vertex_index_bound, std::size_t(get(vim, v)) + 1);
  std::vector<std::size_t> local_vertex(vertex_index_bound, no_index);

  wm.triangles.resize(faces.size());
  for(std::size_t t = 0; t < faces.size(); ++t)
  {
    int k = 0;
    for(auto v : vertices_around_face(halfedge(faces[t], tmesh), tmesh))
    {
      std::size_t& local = local_vertex[get(vim, v)];
      if(local == no_index)
      {
        local = wm.vertices.size();
        wm.vertices.push_back(v);
      }
      wm.triangles[t][k++] = Index(local);
    }
  }

  // Working relative to a vertex of the mesh keeps the digits that matter for a mesh far
  // from the origin: differences of nearby positions lose nothing to a large offset.
  if(!wm.vertices.empty())
    wm.origin = to_vec3(get(vpm, wm.vertices.front()));
  wm.positions.reserve(wm.vertices.size());
  wm.is_fixed.reserve(wm.vertices.size());
  for(auto v : wm.vertices)
  {
    wm.positions.push_back(to_vec3(get(vpm, v)) - wm.origin);
    bool fixed = get(vcm, v);
    for(auto h : halfedges_around_target(halfedge(v, tmesh), tmesh))
      if(!is_border(h, tmesh) && face_position(face(h, tmesh)) == no_index)
        fixed = true;
    wm.is_fixed.push_back(fixed ? 1 : 0);
  }
  wm.vertex_faces = incident_faces(wm.triangles, wm.vertices.size());
  wm.mean_edge_length = mean_edge_length(tmesh, wm, faces, face_position);
  return wm;
}

// Writes the positions of the vertices that may move back into `vpm`.
template <typename TriangleMesh, typename VertexPointMap, typename Point>
void write_positions(const Working_mesh<TriangleMesh>& wm, VertexPointMap vpm)
{
  for(std::size_t v = 0; v < wm.vertices.size(); ++v)
    if(!wm.is_fixed[v])
    {
      const Vec3 p = wm.positions[v] + wm.origin;
      put(vpm, wm.vertices[v], Point(p.x, p.y, p.z));
    }
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
