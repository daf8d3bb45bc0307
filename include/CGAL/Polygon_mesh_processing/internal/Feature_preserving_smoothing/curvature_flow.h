// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_CURVATURE_FLOW_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_CURVATURE_FLOW_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The implicit mean curvature flow of the curvature-flow fallback (doc/algorithm.md,
// "The curvature-flow fallback"; Desbrun, Meyer, Schroeder and Barr, "Implicit fairing
// of irregular meshes using diffusion and curvature flow", SIGGRAPH 1999): one step of
// length dt solves
//
//   (M + dt K) p' = M p                                                      (flow step)
//
// with M the lumped vertex areas (a third of the areas of the faces around each vertex)
// and K the cotangent stiffness matrix of the current positions: for the corner o of a
// face, opposite the edge ij, w = cot(o) / 2 adds w to K_ii and K_jj and -w to K_ij and
// K_ji. K is the Dirichlet energy of the piecewise linear positions, positive
// semidefinite whatever the triangles' shapes (with the cotangents of a degenerate
// triangle scaled together, triangle_cotangents()), so M + dt K is positive definite and
// conjugate gradients solve it, one coordinate at a time, preconditioned by its diagonal.

// The largest cotangent a corner weighs with (a corner of about 0.06 degrees): a
// degenerate triangle's largest weighs with this, not with a division by its zero area.
constexpr double curvature_flow_largest_cotangent = 1e3;
// The conjugate gradients' relative residual and most iterations per step.
constexpr double curvature_flow_solver_tolerance = 1e-10;
constexpr int curvature_flow_solver_iterations = 1000;

// The cotangents of the corners of the triangle abc, in the order a, b, c, over one
// denominator for the three: twice the triangle's area, or its largest |cosine part|
// (dot product of the corner's edges) over curvature_flow_largest_cotangent where that
// is larger (a degenerate triangle). The triangle's stiffness is then its exact one
// times a positive factor of at most 1, so K stays positive semidefinite whatever the
// triangles' shapes: cotangents clamped corner by corner break the identity
// cot(a) cot(b) + cot(b) cot(c) + cot(c) cot(a) = 1 of a triangle, and a sliver's
// stiffness turns indefinite. All 0 where the three points coincide.
inline std::array<double, 3> triangle_cotangents(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const std::array<double, 3> cosine_parts{dot(b - a, c - a), dot(c - b, a - b), dot(a - c, b - c)};
  double denominator = length(cross(b - a, c - a));
  for(double part : cosine_parts)
    denominator = (std::max)(denominator, std::abs(part) / curvature_flow_largest_cotangent);
  if(!(denominator > 0))
    return {0.0, 0.0, 0.0};
  return {cosine_parts[0] / denominator, cosine_parts[1] / denominator, cosine_parts[2] / denominator};
}

// The lumped vertex areas of M: a third of the area of each face around a vertex.
inline std::vector<double> lumped_vertex_areas(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions)
{
  std::vector<double> areas(positions.size(), 0.0);
  for(const Triangle& t : triangles)
  {
    const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    const double third = length(cross(b - a, c - a)) / 6.0;
    for(Index v : t)
      areas[v] += third;
  }
  return areas;
}

// The rows of M + dt K, by vertex: the off-diagonal entries of the vertex's neighbours
// that move, and its diagonal; `rhs` is M p plus the terms of the held neighbours. A held
// vertex's row is its diagonal 1 alone, its right-hand side its position.
struct Flow_system
{
  std::vector<std::size_t> offsets; // the entries of v are [offsets[v], offsets[v + 1])
  std::vector<Index> columns;
  std::vector<double> values;
  std::vector<double> diagonal;
  std::vector<Vec3> rhs;
};

// The system of one flow step of length dt from `positions`; `held` (or no area) keeps a
// vertex where it is.
inline Flow_system flow_system(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                               const std::vector<Vec3>& positions, const std::vector<unsigned char>& held, double dt)
{
  const std::size_t n = positions.size();
  const std::vector<double> areas = lumped_vertex_areas(triangles, positions);
  const auto moves = [&](std::size_t v) { return !held[v] && areas[v] > 0; };
  Flow_system system;
  system.offsets.assign(1, 0);
  system.diagonal.resize(n);
  system.rhs.resize(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    const std::size_t row = system.columns.size();
    if(!moves(v))
    {
      system.diagonal[v] = 1.0;
      system.rhs[v] = positions[v];
      system.offsets.push_back(row);
      continue;
    }
    double diagonal = areas[v];
    Vec3 rhs = areas[v] * positions[v];
    for(Index t : vertex_faces.row(v))
    {
      const Triangle& corners = triangles[t];
      const int k = corners[0] == v ? 0 : corners[1] == v ? 1 : 2;
      const Index i = corners[(k + 1) % 3], j = corners[(k + 2) % 3];
      // the edge vi is opposite the corner j, the edge vj opposite i
      const std::array<double, 3> cotangents = triangle_cotangents(positions[v], positions[i], positions[j]);
      const double wi = 0.5 * dt * cotangents[2];
      const double wj = 0.5 * dt * cotangents[1];
      for(const auto& [neighbor, w] : {std::pair<Index, double>{i, wi}, std::pair<Index, double>{j, wj}})
      {
        diagonal += w;
        if(!moves(neighbor))
        {
          rhs += w * positions[neighbor];
          continue;
        }
        const auto first = system.columns.begin() + std::ptrdiff_t(row);
        const auto found = std::find(first, system.columns.end(), neighbor);
        if(found != system.columns.end())
          system.values[std::size_t(found - system.columns.begin())] -= w;
        else
        {
          system.columns.push_back(neighbor);
          system.values.push_back(-w);
        }
      }
    }
    system.diagonal[v] = diagonal;
    system.rhs[v] = rhs;
    system.offsets.push_back(system.columns.size());
  }
  return system;
}

// x = (M + dt K)^-1 b for one coordinate (`coordinate` picks x, y or z of the vectors),
// by conjugate gradients preconditioned by the diagonal, starting from `solution`. False
// when the relative residual is still above curvature_flow_solver_tolerance after
// curvature_flow_solver_iterations.
inline bool solve_flow_coordinate(const Flow_system& system, double Vec3::*coordinate, std::vector<Vec3>& solution)
{
  const std::size_t n = system.diagonal.size();
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {
    for(std::size_t v = 0; v < n; ++v)
    {
      double sum = system.diagonal[v] * x[v];
      for(std::size_t e = system.offsets[v]; e < system.offsets[v + 1]; ++e)
        sum += system.values[e] * x[system.columns[e]];
      y[v] = sum;
    }
  };
  const auto dot_of = [n](const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0;
    for(std::size_t v = 0; v < n; ++v)
      sum += a[v] * b[v];
    return sum;
  };
  std::vector<double> x(n), residual(n), preconditioned(n), direction(n), image(n);
  double rhs_norm = 0;
  for(std::size_t v = 0; v < n; ++v)
  {
    x[v] = solution[v].*coordinate;
    rhs_norm += (system.rhs[v].*coordinate) * (system.rhs[v].*coordinate);
  }
  product(x, image);
  for(std::size_t v = 0; v < n; ++v)
  {
    residual[v] = system.rhs[v].*coordinate - image[v];
    direction[v] = preconditioned[v] = residual[v] / system.diagonal[v];
  }
  const double tolerance = curvature_flow_solver_tolerance * curvature_flow_solver_tolerance * rhs_norm;
  double alignment = dot_of(residual, preconditioned);
  bool converged = dot_of(residual, residual) <= tolerance;
  for(int it = 0; it < curvature_flow_solver_iterations && !converged; ++it)
  {
    product(direction, image);
    const double curvature = dot_of(direction, image);
    if(!(curvature > 0))
      return false;
    const double step = alignment / curvature;
    for(std::size_t v = 0; v < n; ++v)
    {
      x[v] += step * direction[v];
      residual[v] -= step * image[v];
      preconditioned[v] = residual[v] / system.diagonal[v];
    }
    converged = dot_of(residual, residual) <= tolerance;
    const double next_alignment = dot_of(residual, preconditioned);
    for(std::size_t v = 0; v < n; ++v)
      direction[v] = preconditioned[v] + (next_alignment / alignment) * direction[v];
    alignment = next_alignment;
  }
  if(!converged)
    return false;
  for(std::size_t v = 0; v < n; ++v)
    solution[v].*coordinate = x[v];
  return true;
}

// One flow step of length dt from `positions` into `next` (the flow step above). The
// vertices `held` marks, and those with no area, keep their positions. False, with `next`
// unspecified, when the solver does not converge or a position is not finite.
inline bool curvature_flow_step(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces,
                                const std::vector<Vec3>& positions, const std::vector<unsigned char>& held, double dt,
                                std::vector<Vec3>& next)
{
  const Flow_system system = flow_system(triangles, vertex_faces, positions, held, dt);
  next = positions;
  for(double Vec3::*coordinate : {&Vec3::x, &Vec3::y, &Vec3::z})
    if(!solve_flow_coordinate(system, coordinate, next))
      return false;
  return std::all_of(next.begin(), next.end(),
                     [](const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
