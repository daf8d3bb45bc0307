// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Faces renumbered for locality: in the order of the Morton (Z-order) curve through
// their centroids, so that the faces of a neighbourhood, and the vertices they share,
// lie near each other in memory. A mesh's own order need not have this property: Loop
// subdivision, for one, appends the new faces far from their neighbours, and reading
// the neighbours' normals then misses the cache (measured in doc/performance.md).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOCALITY_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOCALITY_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The 21 low bits of `x` spread out to every third bit.
inline std::uint64_t spread_bits(std::uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The Morton code of `p` in the cube of side `extent` at `low`, 21 bits per axis. A
// coordinate that is not finite counts as the cube's corner, so it can never reach the
// conversion to an integer.
inline std::uint64_t morton_code(const Vec3& p, const Vec3& low, double extent)
{
  constexpr double cells = double((1u << 21) - 1);
  auto cell = [&](double x, double x0) -> std::uint64_t {
    const double t = (x - x0) / extent * cells;
    return std::isfinite(t) ? std::uint64_t((std::min)((std::max)(t, 0.0), cells)) : 0;
  };
  return spread_bits(cell(p.x, low.x)) | spread_bits(cell(p.y, low.y)) << 1 | spread_bits(cell(p.z, low.z)) << 2;
}

// The positions 0 .. n-1 of `points` in the order of their Morton codes (ties: in
// their own order).
inline std::vector<Index> morton_order(const std::vector<Vec3>& points)
{
  const double big = (std::numeric_limits<double>::max)();
  Vec3 low{big, big, big}, high{-big, -big, -big};
  for(const Vec3& p : points)
  {
    low = {(std::min)(low.x, p.x), (std::min)(low.y, p.y), (std::min)(low.z, p.z)};
    high = {(std::max)(high.x, p.x), (std::max)(high.y, p.y), (std::max)(high.z, p.z)};
  }
  const double extent = (std::max)({high.x - low.x, high.y - low.y, high.z - low.z});
  std::vector<std::pair<std::uint64_t, Index>> keyed(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    keyed[i] = {extent > 0 ? morton_code(points[i], low, extent) : 0, Index(i)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<Index> order(points.size());
  for(std::size_t i = 0; i < keyed.size(); ++i)
    order[i] = keyed[i].second;
  return order;
}

// The faces of `faces` in the order of the Morton curve through their centroids.
// compute_face_neighborhoods() over this list numbers the faces in this order.
template <typename FaceRange, typename TriangleMesh, typename VertexPointMap>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
in_locality_order(const FaceRange& faces, const TriangleMesh& tmesh, VertexPointMap vpm)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> list(faces.begin(), faces.end());
  std::vector<Vec3> centroids(list.size());
  for(std::size_t t = 0; t < list.size(); ++t)
  {
    Vec3 sum;
    double corners = 0;
    for(auto v : vertices_around_face(halfedge(list[t], tmesh), tmesh))
    {
      sum += to_vec3(get(vpm, v));
      corners += 1;
    }
    centroids[t] = (1.0 / corners) * sum;
  }
  const std::vector<Index> order = morton_order(centroids);
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> ordered(list.size());
  for(std::size_t t = 0; t < order.size(); ++t)
    ordered[t] = list[order[t]];
  return ordered;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
