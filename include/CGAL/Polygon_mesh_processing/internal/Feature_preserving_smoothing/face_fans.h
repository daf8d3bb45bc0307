// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Faces of a set around a vertex, and where each face of a mesh stands in a list: what
// compute_face_neighborhoods() and the working mesh are built from.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_FANS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_FANS_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

// Maps the index of every face of `tmesh` (through `fim`) to its position in `face_list`,
// or to `no_index` for a face outside `face_list`.
template <typename TriangleMesh, typename FaceIndexMap, typename FaceList>
std::vector<std::size_t> positions_in_list(const TriangleMesh& tmesh, FaceIndexMap fim,
                                           const FaceList& face_list)
{
  std::size_t size = 0;
  for(auto f : faces(tmesh))
    size = (std::max)(size, std::size_t(get(fim, f)) + 1);
  std::vector<std::size_t> position(size, no_index);
  for(std::size_t i = 0; i < face_list.size(); ++i)
    position[get(fim, face_list[i])] = i;
  return position;
}

// Appends to `out` the faces of the set met when turning around the target vertex of
// `h` from face(h), in both directions, stopping at a border, a constrained edge or a
// face outside the set. `face_position(f)` is `no_index` for faces outside the set.
template <typename TriangleMesh, typename EdgeIsConstrainedMap, typename FacePosition>
void collect_fan_around_target(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                               const TriangleMesh& tmesh, EdgeIsConstrainedMap ecm,
                               const FacePosition& face_position, std::vector<Index>& out)
{
  const auto start_face = face(h, tmesh);
  // the step limit only guards against corrupted combinatorics
  const std::size_t max_steps = num_faces(tmesh) + 1;

  // turns across the edge of next(g), then of g: returns whether a full turn happened
  auto turn = [&](bool across_next) {
    auto g = h;
    for(std::size_t step = 0; step < max_steps; ++step)
    {
      const auto crossed = across_next ? next(g, tmesh) : g;
      if(get(ecm, edge(crossed, tmesh)))
        return false;
      const auto opp = opposite(crossed, tmesh);
      if(is_border(opp, tmesh))
        return false;
      const auto f = face(opp, tmesh);
      if(f == start_face)
        return true;
      const std::size_t p = face_position(f);
      if(p == no_index)
        return false;
      out.push_back(Index(p));
      g = across_next ? opp : prev(opp, tmesh);
    }
    return false;
  };
  if(!turn(true))
    turn(false);
}

} // namespace Feature_preserving_smoothing
} // namespace internal

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
