// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VOLUME_RESTORATION_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VOLUME_RESTORATION_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/low_pass_filter.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vertex_update.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// Volume restoration (doc/algorithm.md, "Volume restoration"): the enclosed volume of
// the triangles at `positions`, V = 1/6 sum over faces abc of a . (b x c) (the divergence
// theorem; meaningful where the triangles close a surface), in fixed blocks of faces, so
// that the sum does not depend on the threads.
template <typename ConcurrencyTag>
double enclosed_volume(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions)
{
  const std::array<double, 1> sums = block_sums<ConcurrencyTag, 1>(triangles.size(), [&](std::size_t f) {
    const Triangle& t = triangles[f];
    return std::array<double, 1>{dot(positions[t[0]], cross(positions[t[1]], positions[t[2]]))};
  });
  return sums[0] / 6.0;
}

// The enclosed volume (enclosed_volume()) of the triangles at `positions` moved by
// `offset` along `directions`, and its derivative with respect to `offset`:
//
//   V(t)  = 1/6 sum over faces abc of a(t) . (b(t) x c(t)),   p(t) = p + t d(p),
//   V'(t) = 1/6 sum over faces of d_a . (b x c) + d_b . (c x a) + d_c . (a x b)
//
// in the same fixed blocks of faces.
template <typename ConcurrencyTag>
std::array<double, 2> offset_volume(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                                    const std::vector<Vec3>& directions, double offset)
{
  const std::array<double, 2> sums = block_sums<ConcurrencyTag, 2>(triangles.size(), [&](std::size_t f) {
    const Triangle& t = triangles[f];
    const Vec3 a = positions[t[0]] + offset * directions[t[0]], b = positions[t[1]] + offset * directions[t[1]],
               c = positions[t[2]] + offset * directions[t[2]];
    return std::array<double, 2>{dot(a, cross(b, c)), dot(directions[t[0]], cross(b, c)) +
                                                        dot(directions[t[1]], cross(c, a)) +
                                                        dot(directions[t[2]], cross(a, b))};
  });
  return {sums[0] / 6.0, sums[1] / 6.0};
}

// Newton's steps on V(t) = `target` (offset_volume()) from t = 0 stop after at most this
// many, or once V is within volume_restoration_tolerance of `target` relatively.
constexpr int volume_restoration_most_steps = 8;
constexpr double volume_restoration_tolerance = 1e-12;

// The offset t along the unit vertex normals d of `positions` that gives the triangles the
// enclosed volume `target`: each vertex v that may move (`movable`) goes to
// within_bound(p + t d, centres[v], radii[v]) (vertex_update.h), the others keep their
// place, and |t| is at most `largest`. Newton's steps from t = 0, V' that of the moves
// left whole (V is a cubic in t, increasing near 0 on a closed surface with outward
// normals; the balls only slow the steps). 0, and nothing moved, where V' is not
// positive or a step is not finite; else the moved positions replace `positions`.
template <typename ConcurrencyTag>
double restore_enclosed_volume(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                               const std::vector<unsigned char>& movable, const std::vector<Vec3>& centres,
                               const std::vector<double>& radii, double target, double largest,
                               std::vector<Vec3>& positions)
{
  std::vector<Vec3> directions = vertex_normals<ConcurrencyTag>(triangles, vertex_faces, positions);
  for(std::size_t v = 0; v < directions.size(); ++v)
    if(!movable[v])
      directions[v] = Vec3{};
  std::vector<Vec3> moved = positions;
  const auto place = [&](double offset) {
    parallel_for<ConcurrencyTag>(positions.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t v = first; v < last; ++v)
        if(movable[v])
          moved[v] = within_bound(positions[v] + offset * directions[v], centres[v], radii[v]);
    });
  };
  double offset = 0;
  for(int step = 0; step < volume_restoration_most_steps; ++step)
  {
    place(offset);
    const std::array<double, 2> volume = offset_volume<ConcurrencyTag>(triangles, moved, directions, 0.0);
    if(std::abs(volume[0] - target) <= volume_restoration_tolerance * std::abs(target))
      break;
    const double next = offset + (target - volume[0]) / volume[1];
    if(!(volume[1] > 0.0) || !std::isfinite(next))
      return 0.0;
    offset = (std::max)(-largest, (std::min)(largest, next));
  }
  place(offset);
  positions.swap(moved);
  return offset;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VOLUME_RESTORATION_H
