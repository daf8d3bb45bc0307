// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The noise level of a mesh, estimated from the mesh itself, and the displacement bound
// that follows from it (doc/algorithm.md, "Do no harm").

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NOISE_ESTIMATE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NOISE_ESTIMATE_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/median.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// A face whose nearest neighbour normal is farther than this (|n - e| > 1: 60 degrees)
// sits among features only (a tetrahedron, a coarse prism): it says nothing of noise.
constexpr double feature_only_normal_distance = 1.0;

// Gaussian noise of standard deviation s along the vertex normals gives a median
// |n(T) - e(T)| l(T) of this times s, and a median quadric-fit residual of the next
// times s (measured on fandisk and anchor_dense, s = 0.05 to 0.1 mean edge lengths;
// doc/algorithm.md, "Do no harm").
constexpr double nearest_normal_noise_response = 0.62;
constexpr double quadric_fit_noise_response = 1.0;

// An estimate below this fraction of the mean edge length is rounding (coplanar faces
// whose computed normals differ in the last bits), not noise.
constexpr double rounding_noise_floor = 1e-9;

// The automatic displacement bound is this many times the estimated noise level: noise
// along the normals wants 3 (fewer cost accuracy), noise in random directions 5 or more
// (the estimate sees its normal part only); 4 is the compromise measured in
// doc/algorithm.md, "Do no harm".
constexpr double automatic_displacement_bound_factor = 4.0;

// The automatic root mean square displacement bound is this many times the estimated
// noise level: the smoothing stops once the vertices have moved, on average, as far
// as the noise explains (the discrepancy principle; doc/algorithm.md, "Do no harm").
constexpr double automatic_rms_displacement_bound_factor = 1.5;

// The face term of the estimate: the median over the faces T with a neighbour of
// |n(T) - e(T)| l(T), the distance from the normal to the nearest normal of the 1-ring
// (eq. 9) times the mean edge length of T. Zero on a clean CAD mesh (a face has a
// coplanar neighbour), of order curvature x l^2 on a clean curved one. Faces among
// features only are left out; no face left gives 0.
template <typename ConcurrencyTag>
double nearest_normal_noise(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                            const Compressed_rows& neighbors, const std::vector<Vec3>& normals)
{
  std::vector<double> values(triangles.size(), -1.0);
  parallel_for<ConcurrencyTag>(triangles.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t t = first; t < last; ++t)
    {
      if(is_zero(normals[t]))
        continue;
      double nearest = (std::numeric_limits<double>::max)();
      for(Index j : neighbors.row(t))
        if(!is_zero(normals[j]))
          nearest = (std::min)(nearest, length(normals[j] - normals[t]));
      if(nearest > feature_only_normal_distance)
        continue;
      const Triangle& tri = triangles[t];
      const Vec3 &a = positions[tri[0]], &b = positions[tri[1]], &c = positions[tri[2]];
      values[t] = nearest * (length(b - a) + length(c - b) + length(a - c)) / 3.0;
    }
  });
  values.erase(std::remove(values.begin(), values.end(), -1.0), values.end());
  return values.empty() ? 0.0 : lower_median(values);
}

// The vertices within two edges of `v`, `v` left out: the corners of the faces around
// its neighbours, each once.
inline void two_ring(std::size_t v, const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                     std::vector<Index>& ring)
{
  ring.clear();
  auto add_corners_of_faces_around = [&](std::size_t w) {
    for(Index t : vertex_faces.row(w))
      for(Index u : triangles[t])
        if(u != v && std::find(ring.begin(), ring.end(), u) == ring.end())
          ring.push_back(u);
  };
  add_corners_of_faces_around(v);
  const std::size_t first_ring = ring.size();
  for(std::size_t k = 0; k < first_ring; ++k)
    add_corners_of_faces_around(ring[k]);
}

// Solves the symmetric n x n system `a` x = `b` (row-major, overwritten) by Gaussian
// elimination with partial pivoting; false when a pivot falls below `min_pivot` times
// the largest diagonal entry (points too few or too collinear to fit).
template <int n>
bool solve_small_system(double (&a)[n][n], double (&b)[n], double min_pivot)
{
  double scale = 0;
  for(int i = 0; i < n; ++i)
    scale = (std::max)(scale, std::abs(a[i][i]));
  for(int c = 0; c < n; ++c)
  {
    int pivot = c;
    for(int r = c + 1; r < n; ++r)
      if(std::abs(a[r][c]) > std::abs(a[pivot][c]))
        pivot = r;
    if(!(std::abs(a[pivot][c]) > min_pivot * scale))
      return false;
    for(int k = 0; k < n; ++k)
      std::swap(a[c][k], a[pivot][k]);
    std::swap(b[c], b[pivot]);
    for(int r = c + 1; r < n; ++r)
    {
      const double f = a[r][c] / a[c][c];
      for(int k = c; k < n; ++k)
        a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for(int c = n - 1; c >= 0; --c)
  {
    for(int k = c + 1; k < n; ++k)
      b[c] -= a[c][k] * b[k];
    b[c] /= a[c][c];
  }
  return true;
}

// The height of `p` above the quadric z = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2
// fitted by least squares to `points`, in a frame whose z axis is `normal`; lengths are
// divided by `unit` for conditioning. A smooth surface is a quadric to second order, so
// the residual is of third order in the edge length where noise makes it of the order
// of the noise; no fit (too few or collinear points) gives a negative value.
inline double quadric_residual(const Vec3& p, const Vec3& normal, const std::vector<Vec3>& positions,
                               const std::vector<Index>& points, double unit)
{
  constexpr int unknowns = 6;
  if(points.size() < 2 * unknowns)
    return -1.0;
  const Vec3 helper = std::abs(normal.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 t1 = normalized_or_zero(cross(normal, helper), 0.0);
  const Vec3 t2 = cross(normal, t1);
  double a[unknowns][unknowns] = {};
  double b[unknowns] = {};
  for(Index u : points)
  {
    const Vec3 d = (1.0 / unit) * (positions[u] - p);
    const double x = dot(d, t1), y = dot(d, t2), z = dot(d, normal);
    const double row[unknowns] = {1.0, x, y, x * x, x * y, y * y};
    for(int i = 0; i < unknowns; ++i)
    {
      for(int j = 0; j < unknowns; ++j)
        a[i][j] += row[i] * row[j];
      b[i] += row[i] * z;
    }
  }
  if(!solve_small_system(a, b, 1e-8))
    return -1.0;
  return std::abs(b[0]) * unit;
}

// At most this many vertices, evenly spread over the numbering, take part in the
// vertex term: a median of that many is as good as of all (its relative standard error
// is about 1%), at a cost that does not grow with the mesh (doc/performance.md).
constexpr std::size_t noise_sample_vertices = 1 << 14;

// Fewer quadric fits than this are too few to tell noise from shape (a 14-vertex star,
// a coarse polyhedron): the vertex term is then 0, and so is the estimate.
constexpr std::size_t min_noise_fits = 64;

// The vertex term of the estimate: the median over interior vertices (a sample of
// them on large meshes) of the residual of the vertex against the quadric fitted to
// its 2-ring. Small where a clean mesh is smooth, even coarse and curved; large at
// sharp features, which the face term does not suffer. Fewer than `min_noise_fits`
// fits give 0.
template <typename ConcurrencyTag>
double quadric_fit_noise(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                         const Compressed_rows& vertex_faces, const Face_geometry& geometry)
{
  const std::size_t n = positions.size();
  const std::size_t stride = (std::max<std::size_t>)(1, (n + noise_sample_vertices - 1) / noise_sample_vertices);
  const std::size_t samples = (n + stride - 1) / stride;
  std::vector<double> values(samples, -1.0);
  parallel_for<ConcurrencyTag>(samples, [&](std::size_t first, std::size_t last) {
    std::vector<Index> ring;
    for(std::size_t s = first; s < last; ++s)
    {
      const std::size_t v = s * stride;
      Vec3 normal;
      double area = 0, edges = 0;
      for(Index t : vertex_faces.row(v))
      {
        normal += geometry.areas[t] * geometry.normals[t];
        area += geometry.areas[t];
      }
      const Vec3 nv = normalized_or_zero(normal, min_normal_length * area);
      if(is_zero(nv))
        continue;
      two_ring(v, triangles, vertex_faces, ring);
      for(Index u : ring)
        edges += length(positions[u] - positions[v]);
      if(!ring.empty() && edges > 0)
        values[s] = quadric_residual(positions[v], nv, positions, ring, edges / double(ring.size()));
    }
  });
  values.erase(std::remove_if(values.begin(), values.end(), [](double x) { return x < 0; }), values.end());
  return values.size() < min_noise_fits ? 0.0 : lower_median(values);
}

// The noise level of the mesh: an estimate of the standard deviation, in units of
// length, of the noise along the surface normal. Each term is inflated by one thing
// noise is not (the face term by curvature, the vertex term by sharp features), so the
// estimate is the smaller of the two, each scaled to read s under Gaussian noise of
// standard deviation s. Zero on a clean CAD mesh.
template <typename ConcurrencyTag>
double estimate_noise_level(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                            const Compressed_rows& neighbors, const Compressed_rows& vertex_faces,
                            const Face_geometry& geometry)
{
  const double face_term = nearest_normal_noise<ConcurrencyTag>(triangles, positions, neighbors, geometry.normals) /
                           nearest_normal_noise_response;
  if(face_term == 0.0)
    return 0.0;
  const double vertex_term =
    quadric_fit_noise<ConcurrencyTag>(triangles, positions, vertex_faces, geometry) / quadric_fit_noise_response;
  return (std::min)(face_term, vertex_term);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
