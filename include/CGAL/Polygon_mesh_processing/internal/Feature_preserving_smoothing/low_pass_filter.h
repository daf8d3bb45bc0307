// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOW_PASS_FILTER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_LOW_PASS_FILTER_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <array>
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

// The corners the umbrella step (below) adds for each vertex v, in its order: the
// corners other than v of each face around v, in the order of `vertex_faces`, and the
// step's weight 0.5 / faces(v), 0 where v keeps its value (fixed, or on no face). Made
// by one walk of the faces, so that each of the low-pass filter's steps reads flat rows
// (doc/performance.md, "The low-pass candidate's cost").
struct Umbrella_rings
{
  std::vector<std::size_t> offsets; // the row of v is corners[offsets[v], offsets[v + 1])
  std::vector<Index> corners;
  std::vector<double> weights;
};

template <typename ConcurrencyTag>
Umbrella_rings umbrella_rings(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                              const std::vector<unsigned char>& is_fixed)
{
  const std::size_t n = vertex_faces.number_of_rows();
  Umbrella_rings rings;
  rings.offsets.assign(n + 1, 0);
  rings.weights.assign(n, 0.0);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      std::size_t corners = 0;
      for(Index t : vertex_faces.row(v))
        for(Index w : triangles[t])
          corners += w != v;
      rings.offsets[v + 1] = corners;
      const std::size_t faces = vertex_faces.row(v).size();
      rings.weights[v] = is_fixed[v] || faces == 0 ? 0.0 : 0.5 / double(faces);
    }
  });
  for(std::size_t v = 0; v < n; ++v)
    rings.offsets[v + 1] += rings.offsets[v];
  rings.corners.resize(rings.offsets[n]);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      std::size_t k = rings.offsets[v];
      for(Index t : vertex_faces.row(v))
        for(Index w : triangles[t])
          if(w != v)
            rings.corners[k++] = w;
    }
  });
  return rings;
}

// Two fields the low-pass filter steps together (the filtered positions and their
// response to the probe), so that a step walks the rings once for both.
struct Vec3_pair
{
  Vec3 first, second;
};

inline Vec3_pair operator+(const Vec3_pair& a, const Vec3_pair& b) { return {a.first + b.first, a.second + b.second}; }
inline Vec3_pair operator-(const Vec3_pair& a, const Vec3_pair& b) { return {a.first - b.first, a.second - b.second}; }
inline Vec3_pair operator*(double s, const Vec3_pair& a) { return {s * a.first, s * a.second}; }
inline Vec3_pair& operator+=(Vec3_pair& a, const Vec3_pair& b) { a = a + b; return a; }

// The umbrella step u'(v) = u(v) + factor (U(v) - u(v)), where U(v) is the mean over
// the faces around v of the midpoint of their two other corners: the mean of v's
// neighbours (each inner one is on two of its faces) on a closed mesh, the uniform
// Laplacian. Fixed vertices and vertices without faces keep their value. `Value` is a
// Vec3 or a Vec3_pair (each field stepped as alone).
template <typename ConcurrencyTag, typename Value>
void umbrella_step(const Umbrella_rings& rings, double factor, const std::vector<Value>& values,
                   std::vector<Value>& stepped)
{
  stepped.resize(values.size());
  parallel_for<ConcurrencyTag>(values.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      const double weight = rings.weights[v];
      if(weight == 0.0)
      {
        stepped[v] = values[v];
        continue;
      }
      Value sum{};
      for(std::size_t k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k)
        sum += values[rings.corners[k]];
      stepped[v] = values[v] + factor * (weight * sum - values[v]);
    }
  });
}

// One step of the low-pass filter: the umbrella step with lambda, then with mu, on
// `values` in place (`buffer` is scratch). Linear in the values of the free vertices.
template <typename ConcurrencyTag, typename Value>
void low_pass_step(const Umbrella_rings& rings, std::vector<Value>& values, std::vector<Value>& buffer)
{
  umbrella_step<ConcurrencyTag>(rings, low_pass_lambda, values, buffer);
  umbrella_step<ConcurrencyTag>(rings, low_pass_mu, buffer, values);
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

// What the scores of a smoothing read, along the unit vertex normals N. With
// r(v) = N(v) . (result(v) - input(v)) the residual, b(v) = probe_sign(v) the probe and
// s(v) = N(v) . response(v), where `response` is the smoothing's change when its input
// moves by b(v) N(v) per vertex (divided by that move's scale):
//
//   residual     = sum_v r(v)^2
//   df           = sum_v b(v) s(v)
//   dirichlet    = sum_T sum_{edges ab of T} (r(a) - r(b))^2
//   dirichlet_df = sum_T sum_{edges ab of T} (b(a) - b(b)) (s(a) - s(b))
//
// and `vertices` the number of vertices with a normal. df estimates the smoothing's
// degrees of freedom, the trace of its derivative J along the normals (Hutchinson's
// estimator; for a nonlinear smoothing, a finite difference of it, Ramani et al. 2008);
// dirichlet_df estimates the trace of L J, L the Laplacian of the graph of the faces'
// edges (an inner edge counted twice), whose form is `dirichlet`. The sums run in fixed
// blocks, added in block order, so they do not depend on the threads.
struct Smoothing_residuals
{
  double residual = 0, df = 0, vertices = 0, dirichlet = 0, dirichlet_df = 0;
};

// probe_sign(v) of the vertices 0 to n - 1, a byte each (the edge sums read each six
// times per face).
inline std::vector<signed char> probe_signs(std::size_t n)
{
  std::vector<signed char> signs(n);
  for(std::size_t v = 0; v < n; ++v)
    signs[v] = static_cast<signed char>(probe_sign(v));
  return signs;
}

// The residuals r(v) and responses s(v) per vertex that smoothing_residuals_at() fills:
// kept by a caller that scores many smoothings of one mesh, so that they are allocated
// once.
struct Residual_fields
{
  std::vector<double> residuals, responses;
};

// smoothing_residuals() of the fields `result_at(v)` and `response_at(v)`, with the probe
// signs `signs` (probe_signs()) and `fields` to work in.
template <typename ConcurrencyTag, typename ResultAt, typename ResponseAt>
Smoothing_residuals smoothing_residuals_at(const std::vector<Triangle>& triangles, const std::vector<Vec3>& input,
                                           const ResultAt& result_at, const ResponseAt& response_at,
                                           const std::vector<Vec3>& normals, const std::vector<signed char>& signs,
                                           Residual_fields& fields)
{
  const std::size_t n = input.size();
  fields.residuals.resize(n);
  fields.responses.resize(n);
  double* const r = fields.residuals.data();
  double* const s = fields.responses.data();
  const signed char* const b = signs.data();
  const std::array<double, 3> vertex_sums = block_sums<ConcurrencyTag, 3>(n, [&](std::size_t v) {
    const Vec3& normal = normals[v];
    r[v] = dot(normal, result_at(v) - input[v]);
    s[v] = dot(normal, response_at(v));
    return std::array<double, 3>{r[v] * r[v], double(b[v]) * s[v], is_zero(normal) ? 0.0 : 1.0};
  });
  const std::array<double, 2> edge_sums = block_sums<ConcurrencyTag, 2>(triangles.size(), [&](std::size_t t) {
    std::array<double, 2> sums{};
    for(std::size_t k = 0; k < 3; ++k)
    {
      const Index a = triangles[t][k], c = triangles[t][(k + 1) % 3];
      const double dr = r[a] - r[c];
      sums[0] += dr * dr;
      sums[1] += (double(b[a]) - double(b[c])) * (s[a] - s[c]);
    }
    return sums;
  });
  return Smoothing_residuals{vertex_sums[0], vertex_sums[1], vertex_sums[2], edge_sums[0], edge_sums[1]};
}

template <typename ConcurrencyTag>
Smoothing_residuals smoothing_residuals(const std::vector<Triangle>& triangles, const std::vector<Vec3>& input,
                                        const std::vector<Vec3>& result, const std::vector<Vec3>& response,
                                        const std::vector<Vec3>& normals)
{
  Residual_fields fields;
  return smoothing_residuals_at<ConcurrencyTag>(
    triangles, input, [&](std::size_t v) -> const Vec3& { return result[v]; },
    [&](std::size_t v) -> const Vec3& { return response[v]; }, normals, probe_signs(input.size()), fields);
}

// The generalised cross-validation score of a smoothing (Craven and Wahba 1979) for
// noise along the normals, n = `vertices`:
//
//   GCV = (residual / n) / (1 - df / n)^2
//
// It estimates the mean squared error of the heights against the noise-free surface up
// to a constant, without knowing the noise level. Infinity when df reaches n (the
// smoothing is the identity, or nothing has a normal).
inline double gcv_score(const Smoothing_residuals& s)
{
  const double remaining = 1.0 - s.df / s.vertices;
  if(!(s.vertices > 0.0) || !(remaining > 0.0))
    return std::numeric_limits<double>::infinity();
  return s.residual / s.vertices / (remaining * remaining);
}

// The noise variance along the normals that a smoothing's residual reads (Wahba's
// estimate, residual / (n - df)); infinity where gcv_score() is.
inline double residual_noise_variance(const Smoothing_residuals& s)
{
  const double remaining = s.vertices - s.df;
  if(!(s.vertices > 0.0) || !(remaining > 0.0))
    return std::numeric_limits<double>::infinity();
  return s.residual / remaining;
}

// The normal-error risk of a smoothing for white noise of variance `noise_variance`
// along the normals (doc/algorithm.md, "The low-pass candidate"): a face's normal error
// is, to first order, the gradient of the height error e = result - noise-free across
// it, so the face-normal error is read by the Dirichlet form e^T L e rather than by
// |e|^2. Stein's unbiased risk estimate of it (Stein 1981), up to a constant:
//
//   risk = dirichlet + 2 noise_variance dirichlet_df
//
// (E e^T L e = E r^T L r + 2 variance trace(L J) - variance trace(L)). The least risk
// wins; NaN or infinity when the variance is.
inline double normal_error_risk(const Smoothing_residuals& s, double noise_variance)
{
  return s.dirichlet + 2.0 * noise_variance * s.dirichlet_df;
}

// The probe field probe_sign(v) N(v).
inline std::vector<Vec3> probe_field(const std::vector<Vec3>& normals)
{
  std::vector<Vec3> field(normals.size());
  for(std::size_t v = 0; v < normals.size(); ++v)
    field[v] = probe_sign(v) * normals[v];
  return field;
}

// The low-pass filter with its number of steps chosen by the normal-error risk: from
// `input`, steps up to `max_steps`, each step's residuals taken with the filter's exact
// response to the probe (it is linear). The noise variance is read at the step of the
// least generalised cross-validation score (residual_noise_variance()), and the steps
// run until neither that score nor the risk with that variance has improved for
// `patience` steps, or until the least score has held for `patience` steps at no less
// than `score_to_beat` (the score of what the filter competes with: it has lost, and
// the steps by the risk need not run on). Returns the step of least risk, its risk, the
// variance and the least score (0 steps and infinite scores when none scored);
// low_pass_filtered() makes its positions.
struct Low_pass_choice
{
  unsigned int steps = 0;
  double risk = std::numeric_limits<double>::infinity();
  double noise_variance = std::numeric_limits<double>::infinity();
  double least_gcv = std::numeric_limits<double>::infinity();
};

template <typename ConcurrencyTag>
Low_pass_choice least_risk_low_pass(const std::vector<Triangle>& triangles, const Umbrella_rings& rings,
                                    const std::vector<Vec3>& input, const std::vector<Vec3>& normals,
                                    unsigned int max_steps, unsigned int patience,
                                    double score_to_beat = std::numeric_limits<double>::infinity())
{
  const std::vector<signed char> signs = probe_signs(input.size());
  std::vector<Vec3_pair> state(input.size()), buffer; // the filtered input and its response to the probe
  for(std::size_t v = 0; v < input.size(); ++v)
    state[v] = Vec3_pair{input[v], double(signs[v]) * normals[v]};
  Residual_fields fields;
  std::vector<Smoothing_residuals> steps; // steps[k - 1] for step k
  double least_gcv = std::numeric_limits<double>::infinity();
  Low_pass_choice best;
  unsigned int least_gcv_step = 0;
  for(unsigned int step = 1; step <= max_steps && step <= (std::max)(least_gcv_step, best.steps) + patience; ++step)
  {
    low_pass_step<ConcurrencyTag>(rings, state, buffer);
    steps.push_back(smoothing_residuals_at<ConcurrencyTag>(
      triangles, input, [&](std::size_t v) -> const Vec3& { return state[v].first; },
      [&](std::size_t v) -> const Vec3& { return state[v].second; }, normals, signs, fields));
    const double gcv = gcv_score(steps.back());
    if(gcv < least_gcv)
    {
      least_gcv = gcv;
      least_gcv_step = step;
    }
    if(least_gcv_step == 0)
      continue;
    if(step >= least_gcv_step + patience && !(least_gcv < score_to_beat))
      break;
    best = Low_pass_choice{};
    best.least_gcv = least_gcv;
    best.noise_variance = residual_noise_variance(steps[least_gcv_step - 1]);
    for(unsigned int k = 1; k <= step; ++k)
    {
      const double risk = normal_error_risk(steps[k - 1], best.noise_variance);
      if(risk < best.risk)
        best.risk = risk, best.steps = k;
    }
  }
  return best;
}

// The low-pass filter's `steps` steps from `input`.
template <typename ConcurrencyTag>
std::vector<Vec3> low_pass_filtered(const Umbrella_rings& rings, const std::vector<Vec3>& input, unsigned int steps)
{
  std::vector<Vec3> filtered = input, buffer;
  for(unsigned int step = 0; step < steps; ++step)
    low_pass_step<ConcurrencyTag>(rings, filtered, buffer);
  return filtered;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
