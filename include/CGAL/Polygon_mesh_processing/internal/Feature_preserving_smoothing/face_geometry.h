// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_GEOMETRY_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_GEOMETRY_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

using Triangle = std::array<Index, 3>;

// A triangle is degenerate when twice its area is below this fraction of its longest
// squared edge: zero-area and collinear triangles, not merely thin ones (a needle of
// aspect ratio 10^6 still counts). Scale-invariant, so scaling a mesh never changes
// which faces take part.
constexpr double degenerate_area_ratio = 1e-14;

// The current geometry of every triangle: unit normal n(T), area A(T) and centroid C
// (eq. 6). A degenerate triangle has a zero normal and a zero area, so it takes part
// in no sum and no comparison. The centroids may be left out (empty) where nothing
// reads them: the vertex update computes them from the positions (triangle_centroid()).
struct Face_geometry
{
  std::vector<Vec3> normals;
  std::vector<double> areas;
  std::vector<Vec3> centroids;

  void resize(std::size_t n, bool with_centroids = true)
  {
    normals.resize(n);
    areas.resize(n);
    if(with_centroids)
      centroids.resize(n);
    else
      std::vector<Vec3>().swap(centroids);
  }
};

// eq. 6: the centroid of the triangle abc.
inline Vec3 triangle_centroid(const Vec3& a, const Vec3& b, const Vec3& c) { return (1.0 / 3.0) * (a + b + c); }

// The normal and the area of the triangle abc.
inline void triangle_normal_and_area(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& normal, double& area)
{
  const Vec3 twice_area_vector = cross(b - a, c - a);
  const double twice_area = length(twice_area_vector);
  const double longest_squared_edge =
    (std::max)({squared_length(b - a), squared_length(c - b), squared_length(a - c)});
  const bool degenerate = !(twice_area > degenerate_area_ratio * longest_squared_edge);
  normal = degenerate ? Vec3{} : (1.0 / twice_area) * twice_area_vector;
  area = degenerate ? 0.0 : 0.5 * twice_area;
}

inline void triangle_geometry(const Vec3& a, const Vec3& b, const Vec3& c,
                              Vec3& normal, double& area, Vec3& centroid)
{
  triangle_normal_and_area(a, b, c, normal, area);
  centroid = triangle_centroid(a, b, c);
}

// Recomputes the normals, areas and (`with_centroids`) centroids of all triangles from
// `positions`.
template <typename ConcurrencyTag>
void compute_face_geometry(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                           Face_geometry& geometry, bool with_centroids = true)
{
  geometry.resize(triangles.size(), with_centroids);
  parallel_for<ConcurrencyTag>(triangles.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t t = first; t < last; ++t)
    {
      const Triangle& tri = triangles[t];
      const Vec3 &a = positions[tri[0]], &b = positions[tri[1]], &c = positions[tri[2]];
      triangle_normal_and_area(a, b, c, geometry.normals[t], geometry.areas[t]);
      if(with_centroids)
        geometry.centroids[t] = triangle_centroid(a, b, c);
    }
  });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
