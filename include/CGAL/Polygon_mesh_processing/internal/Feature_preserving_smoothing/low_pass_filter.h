// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOW_PASS_FILTER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOW_PASS_FILTER_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The two factors of the lambda|mu low-pass filter (Taubin, "A signal processing
// approach to fair surface design", SIGGRAPH 1995), the values MeshLab and Open3D
// default to: a smoothing step, then an inflating one, so that the filter passes low
// frequencies and does not shrink the surface.
constexpr double low_pass_lambda = 0.5;
constexpr double low_pass_mu = -0.53;

// The umbrella step u'(v) = u(v) + factor (U(v) - u(v)), where U(v) is the mean over
// the faces around v of the midpoint of their two other corners: the mean of v's
// neighbours (each inner one is on two of its faces) on a closed mesh, the uniform
// Laplacian. Fixed vertices and vertices without faces keep their value.
template <typename ConcurrencyTag>
void umbrella_step(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                   const std::vector<unsigned char>& is_fixed, double factor, const std::vector<Vec3>& values,
                   std::vector<Vec3>& stepped)
{
  stepped.resize(values.size());
  parallel_for<ConcurrencyTag>(values.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      Vec3 sum;
      std::size_t faces = 0;
      for(Index t : vertex_faces.row(v))
      {
        for(Index w : triangles[t])
          if(w != v)
            sum += values[w];
        ++faces;
      }
      stepped[v] = is_fixed[v] || faces == 0
                     ? values[v]
                     : values[v] + factor * ((0.5 / double(faces)) * sum - values[v]);
    }
  });
}

// One step of the low-pass filter: the umbrella step with lambda, then with mu, on
// `values` in place (`buffer` is scratch). Linear in the values of the free vertices.
template <typename ConcurrencyTag>
void low_pass_step(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                   const std::vector<unsigned char>& is_fixed, std::vector<Vec3>& values, std::vector<Vec3>& buffer)
{
  umbrella_step<ConcurrencyTag>(triangles, vertex_faces, is_fixed, low_pass_lambda, values, buffer);
  umbrella_step<ConcurrencyTag>(triangles, vertex_faces, is_fixed, low_pass_mu, buffer, values);
}

// The unit normal of every vertex, the normalised sum of the area vectors of its
// faces (zero where that sum is degenerate).
template <typename ConcurrencyTag>
std::vector<Vec3> vertex_normals(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                                 const std::vector<Vec3>& positions)
{
  std::vector<Vec3> normals(positions.size());
  parallel_for<ConcurrencyTag>(positions.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      Vec3 sum;
      double longest_squared_edge = 0;
      for(Index t : vertex_faces.row(v))
      {
        const Vec3 &a = positions[triangles[t][0]], &b = positions[triangles[t][1]], &c = positions[triangles[t][2]];
        sum += cross(b - a, c - a);
        longest_squared_edge =
          (std::max)({longest_squared_edge, squared_length(b - a), squared_length(c - b), squared_length(a - c)});
      }
      normals[v] = normalized_or_zero(sum, degenerate_area_ratio * longest_squared_edge);
    }
  });
  return normals;
}

// The probe of the generalised cross-validation: +1 or -1 per vertex, from a hash of
// its number (splitmix64), so the same on every run and for every number of threads.
inline double probe_sign(std::size_t v)
{
  std::uint64_t z = std::uint64_t(v) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return (z >> 63) ? 1.0 : -1.0;
}

// The generalised cross-validation score of a smoothing result (Craven and Wahba 1979)
// for noise along the unit vertex normals N:
//
//   GCV = (1/n) sum_v (N(v) . (result(v) - input(v)))^2 / (1 - df / n)^2,
//
// n the number of vertices with a normal, df the smoothing's degrees of freedom, the
// trace of its derivative along the normals, estimated by a probe (Hutchinson's
// estimator; for a nonlinear smoothing, a finite difference of it, Ramani et al. 2008):
// df = sum_v probe_sign(v) N(v) . response(v), where `response` is the smoothing's
// change when its input moves by probe_sign(v) N(v) per vertex (divided by that move's
// scale). The score estimates the mean squared error against the noise-free surface up
// to a constant, without knowing the noise level; the least score wins. Infinity when
// df reaches n (the smoothing is the identity, or nothing has a normal). The sums run in
// fixed blocks of vertices, added in block order, so the score does not depend on the
// threads.
template <typename ConcurrencyTag>
double gcv_score(const std::vector<Vec3>& input, const std::vector<Vec3>& result, const std::vector<Vec3>& response,
                 const std::vector<Vec3>& normals)
{
  const std::array<double, 3> sums = block_sums<ConcurrencyTag, 3>(input.size(), [&](std::size_t v) {
    const Vec3& n = normals[v];
    const double r = dot(n, result[v] - input[v]);
    return std::array<double, 3>{r * r, probe_sign(v) * dot(n, response[v]), is_zero(n) ? 0.0 : 1.0};
  });
  const double n = sums[2];
  const double remaining = 1.0 - sums[1] / n;
  if(!(n > 0.0) || !(remaining > 0.0))
    return std::numeric_limits<double>::infinity();
  return sums[0] / n / (remaining * remaining);
}

// The probe field probe_sign(v) N(v).
inline std::vector<Vec3> probe_field(const std::vector<Vec3>& normals)
{
  std::vector<Vec3> field(normals.size());
  for(std::size_t v = 0; v < normals.size(); ++v)
    field[v] = probe_sign(v) * normals[v];
  return field;
}

// The low-pass filter with its number of steps chosen by the generalised cross-
// validation: from `input`, steps up to `max_steps`, each scored by gcv_score() with the
// filter's exact response to the probe (it is linear), until the score has not improved
// for `patience` steps. Leaves the positions of the best step in `result` and returns
// that step's number and score (0 and infinity when none scored).
struct Low_pass_choice
{
  unsigned int steps = 0;
  double score = std::numeric_limits<double>::infinity();
};

template <typename ConcurrencyTag>
Low_pass_choice least_gcv_low_pass(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                                   const std::vector<unsigned char>& is_fixed, const std::vector<Vec3>& input,
                                   const std::vector<Vec3>& normals, unsigned int max_steps, unsigned int patience,
                                   std::vector<Vec3>& result)
{
  Low_pass_choice best;
  std::vector<Vec3> filtered = input, response = probe_field(normals), buffer;
  result = input;
  for(unsigned int step = 1; step <= max_steps && step <= best.steps + patience; ++step)
  {
    low_pass_step<ConcurrencyTag>(triangles, vertex_faces, is_fixed, filtered, buffer);
    low_pass_step<ConcurrencyTag>(triangles, vertex_faces, is_fixed, response, buffer);
    const double score = gcv_score<ConcurrencyTag>(input, filtered, response, normals);
    if(score < best.score)
    {
      best = Low_pass_choice{step, score};
      result = filtered;
    }
  }
  return best;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
