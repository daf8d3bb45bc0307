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

#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <CGAL/boost/graph/iterator.h>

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

// `neighborhoods` with its faces renumbered: new face t is old face order[t]. Rows stay
// in increasing order of the new numbers, as compute_face_neighborhoods() gives them.
template <typename TriangleMesh>
Face_neighborhoods<TriangleMesh> renumbered(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                            const std::vector<Index>& order)
{
  std::vector<Index> new_number(order.size());
  for(std::size_t t = 0; t < order.size(); ++t)
    new_number[order[t]] = Index(t);
  std::vector<typename Face_neighborhoods<TriangleMesh>::face_descriptor> faces(order.size());
  Compressed_rows rows;
  std::vector<Index> row;
  for(std::size_t t = 0; t < order.size(); ++t)
  {
    faces[t] = neighborhoods.face(order[t]);
    row.clear();
    for(Index j : neighborhoods.neighbors(order[t]))
      row.push_back(new_number[j]);
    std::sort(row.begin(), row.end());
    rows.push_row(row.begin(), row.end());
  }
  return Face_neighborhoods<TriangleMesh>(std::move(faces), std::move(rows));
}

// `neighborhoods` renumbered along the Morton curve through the centroids of its faces.
template <typename TriangleMesh, typename VertexPointMap>
Face_neighborhoods<TriangleMesh> in_locality_order(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                                   const TriangleMesh& tmesh, VertexPointMap vpm)
{
  std::vector<Vec3> centroids(neighborhoods.size());
  for(std::size_t t = 0; t < neighborhoods.size(); ++t)
  {
    Vec3 sum;
    for(auto v : vertices_around_face(halfedge(neighborhoods.face(t), tmesh), tmesh))
      sum += to_vec3(get(vpm, v));
    centroids[t] = (1.0 / 3.0) * sum;
  }
  return renumbered(neighborhoods, morton_order(centroids));
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
