// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VERTEX_UPDATE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VERTEX_UPDATE_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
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

// The tangential relaxation of P: `lambda` times the part of (the weighted mean of the
// centroids of its faces - P) orthogonal to `n`, the unit weighted mean of their target
// normals (zero when it vanishes), from the sum `weighted_centroids` of w(T) C(T) over
// faces of total weight `total_weight` > 0 (w(T) = A(T) but for the default call's
// exponent; face_weight()). It evens out the triangles (noise in random directions has a
// tangential part that eqs. 4-5, which move P along normals only, never remove) without
// moving P off the surface to first order.
inline Vec3 tangential_relaxation(const Vec3& p, const Vec3& weighted_centroids, const Vec3& n, double total_weight,
                                  double lambda)
{
  const Vec3 d = (1.0 / total_weight) * weighted_centroids - p;
  return lambda * (d - dot(d, n) * n);
}

// A symmetric 3 x 3 matrix: here the weighted sum of m m^T over a vertex's faces.
struct Symmetric3
{
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;

  // adds weight * m m^T
  void add(double weight, const Vec3& m)
  {
    xx += weight * m.x * m.x;
    xy += weight * m.x * m.y;
    xz += weight * m.x * m.z;
    yy += weight * m.y * m.y;
    yz += weight * m.y * m.z;
    zz += weight * m.z * m.z;
  }

  Vec3 operator*(const Vec3& v) const
  {
    return {xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z};
  }
};

// x with (I + s S) x = b for a positive semi-definite S and s >= 0, by the adjugate:
// det(I + s S) >= 1, so there is no division by a vanishing determinant.
inline Vec3 solve_identity_plus(const Symmetric3& S, double s, const Vec3& b)
{
  const double a00 = 1 + s * S.xx, a01 = s * S.xy, a02 = s * S.xz;
  const double a11 = 1 + s * S.yy, a12 = s * S.yz, a22 = 1 + s * S.zz;
  const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
  const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
  const double inverse_det = 1.0 / (a00 * c00 + a01 * c01 + a02 * c02);
  return inverse_det * Vec3{c00 * b.x + c01 * b.y + c02 * b.z, c01 * b.x + c11 * b.y + c12 * b.z,
                            c02 * b.x + c12 * b.y + c22 * b.z};
}

// The tangential relaxation along the features (doc/algorithm.md, "Tangential
// relaxation along the features"):
// `move`, orthogonal to the unit normal n, becomes (I + S / spread)^-1 move, where
// S = P M P is the spread of the target normals across the tangent plane (M = the sum
// `normal_tensor` of w(T) m m^T over the faces, divided by their total weight, w(T) as in
// fitted_position(); P = I - n n^T).
// On a flat patch S is about 0 and the move stays; beside a crease whose two sides' normals
// are each half its dihedral angle theta from n, S has the eigenvalue sin^2(theta / 2)
// across the crease, and the move across it is divided by 1 + sin^2(theta / 2) / spread
// while the move along it stays; at a corner every direction is divided. A zero n (no
// usable normal) leaves S = M. With a `strength` below 1 the map is (I + strength S /
// spread)^-1: strength 0 leaves the move whole.
inline Vec3 along_features(const Vec3& move, const Vec3& n, const Symmetric3& normal_tensor, double total_weight,
                           double spread, double strength = 1.0)
{
  const double w = 1.0 / total_weight;
  const Symmetric3 m{w * normal_tensor.xx, w * normal_tensor.xy, w * normal_tensor.xz,
                     w * normal_tensor.yy, w * normal_tensor.yz, w * normal_tensor.zz};
  const Vec3 v = m * n;
  const double c = dot(n, v);
  // S = M - n v^T - v n^T + c n n^T
  const Symmetric3 across{m.xx - 2 * n.x * v.x + c * n.x * n.x, m.xy - n.x * v.y - v.x * n.y + c * n.x * n.y,
                          m.xz - n.x * v.z - v.x * n.z + c * n.x * n.z, m.yy - 2 * n.y * v.y + c * n.y * n.y,
                          m.yz - n.y * v.z - v.y * n.z + c * n.y * n.z, m.zz - 2 * n.z * v.z + c * n.z * n.z};
  return solve_identity_plus(across, strength / spread, move);
}

// Below this share of its faces' mean weight (their area at the paper's exponent), a
// vertex's smallest face gives it the isotropic relaxation (along_features_strength()).
constexpr double along_features_small_face_share = 0.35;

// The strength of the relaxation along the features at a vertex (doc/algorithm.md, "Small
// faces beside the features"): with r its smallest face's weight over its `faces` faces'
// mean (`total_weight` / `faces`; the weights of fitted_position(), the areas at the
// paper's exponent), 0 up to r = along_features_small_face_share, rising linearly to 1 at
// twice that, so that where a face is small the isotropic relaxation grows it, as
// without the option, rather than holding its vertices beside a crease.
inline double along_features_strength(double smallest_weight, std::size_t faces, double total_weight)
{
  const double r = smallest_weight * double(faces) / total_weight;
  return (std::min)(1.0, (std::max)(0.0, r / along_features_small_face_share - 1.0));
}

// The weights of a vertex update: of the tangential relaxation, `everywhere` for every
// vertex, and `at_folds` instead when it is larger for the vertices of the faces flagged
// in `folded` (fold untangling, step 3; no flags: none); and the exponent of each face's
// area in the weights of eq. 5 and of the relaxation (face_weight()).
struct Vertex_update_weights
{
  double everywhere = 0;
  double at_folds = 0;
  const std::vector<unsigned char>* folded = nullptr;
  double feature_spread = 0; // > 0: `everywhere` along the features (along_features())
  double area_exponent = 1;  // 1: eq. 5 as the paper writes it
};

// The weight w(T) = A(T)^q of a face of area `area` in a vertex update
// (doc/algorithm.md, "The vertex update's face weights"): the paper's A(T) at q = 1, the
// same weight for every face (Sun et al. 2007) at q = 0; a degenerate face (A = 0) keeps
// the weight 0 at every q. q = 3/4 (the default call's) and 1/2 are spelled out with
// square roots: with std::pow the vertex update takes twice as long (doc/performance.md,
// "The vertex update's face weights").
inline double face_weight(double area, double exponent)
{
  if(exponent == 1.0 || area == 0.0)
    return area;
  if(exponent == 0.75)
    return std::sqrt(area * std::sqrt(area));
  if(exponent == 0.5)
    return std::sqrt(area);
  return std::pow(area, exponent);
}

// eqs. 4-5 for one vertex P: P' = P + (1 / sum w(T)) sum_T w(T) [PC . m(T)] m(T) over
// the faces T around P that are not degenerate and have a target normal m(T), with
// w(T) = face_weight(A(T), weights.area_exponent) (the paper's A(T) at exponent 1); P
// stays where it is when there is none. The centroids C come from `triangles` and
// `positions` (eq. 6), the areas from `geometry`. With a tangential weight > 0, the
// tangential relaxation above is added, its sums taken in the same walk over the faces
// with the same w(T) in place of A(T); where it is the fold untangling's (`at_folds`), it
// is also added to `*untangling_move` when given. `*fitted_normal`, when given, becomes
// the vertex's fitted normal: the w-weighted mean of the target normals of those faces,
// normalised (zero when there is none).
inline Vec3 fitted_position(const Vec3& p, Index_row incident_faces, const std::vector<Triangle>& triangles,
                            const std::vector<Vec3>& positions, const Face_geometry& geometry,
                            const std::vector<Vec3>& targets, const Vertex_update_weights& weights = {},
                            Vec3* untangling_move = nullptr, Vec3* fitted_normal = nullptr)
{
  Vec3 displacement, weighted_centroids, weighted_normals;
  Symmetric3 normal_tensor;
  const bool spread = weights.feature_spread > 0.0 && weights.everywhere > 0.0;
  double total_weight = 0.0, smallest_weight = std::numeric_limits<double>::infinity();
  std::size_t faces = 0;
  bool at_fold = false;
  for(Index t : incident_faces)
  {
    at_fold = at_fold || (weights.folded && (*weights.folded)[t]);
    const Vec3& m = targets[t];
    const double weight = face_weight(geometry.areas[t], weights.area_exponent);
    if(weight == 0.0 || is_zero(m))
      continue;
    const Triangle& tri = triangles[t];
    const Vec3 c = triangle_centroid(positions[tri[0]], positions[tri[1]], positions[tri[2]]);
    displacement += (weight * dot(c - p, m)) * m; // eq. 5
    weighted_centroids += weight * c;
    weighted_normals += weight * m;
    if(spread)
    {
      normal_tensor.add(weight, m);
      smallest_weight = (std::min)(smallest_weight, weight);
      ++faces;
    }
    total_weight += weight;
  }
  if(!(total_weight > 0.0))
    return p;
  const Vec3 fitted = p + (1.0 / total_weight) * displacement; // eq. 4
  const bool untangling = at_fold && weights.at_folds > weights.everywhere;
  const double lambda = untangling ? weights.at_folds : weights.everywhere;
  if(!fitted_normal && !(lambda > 0.0))
    return fitted;
  const Vec3 n = normalized_or_zero(weighted_normals, min_normal_length * total_weight);
  if(fitted_normal)
    *fitted_normal = n;
  if(!(lambda > 0.0))
    return fitted;
  const Vec3 relaxation = tangential_relaxation(p, weighted_centroids, n, total_weight, lambda);
  if(untangling && untangling_move)
    *untangling_move += relaxation;
  if(spread && !untangling)
    return fitted + along_features(relaxation, n, normal_tensor, total_weight, weights.feature_spread,
                                   along_features_strength(smallest_weight, faces, total_weight));
  return fitted + relaxation;
}

// Where the vertices were when the smoothing began, in the working frame: anchor v is
// points[v] - origin, the expression the working positions were made by, so it has their
// bits. The points are a copy of the positions (origin 0) or the input's own points.
struct Anchors
{
  const Vec3* points = nullptr;
  Vec3 origin;

  Vec3 operator[](std::size_t v) const { return points[v] - origin; }

  // the first n anchors, the positions the smoothing began from
  std::vector<Vec3> positions(std::size_t n) const
  {
    std::vector<Vec3> result(n);
    for(std::size_t v = 0; v < n; ++v)
      result[v] = (*this)[v];
    return result;
  }
};

// The sum of a vertex's fold-untangling moves, which the displacement bounds leave out,
// in single precision: it only shifts the point the bounds measure from, and a mesh of a
// million vertices keeps 12 MB for it instead of 24.
struct Untangling_move
{
  float x = 0, y = 0, z = 0;

  Vec3 vec() const { return {x, y, z}; }
  static Untangling_move of(const Vec3& v) { return {float(v.x), float(v.y), float(v.z)}; }
};

// How far vertices may end from where they started (the displacement bound): no
// vertex farther than `bound` from its anchor, its input position, plus (when
// `untangling_moves` is given) the sum of its fold-untangling moves, itself held within
// `bound`: the bound leaves those moves out. No anchors: no limit.
struct Displacement_limit
{
  Anchors anchors;
  double bound = 0;
  std::vector<Untangling_move>* untangling_moves = nullptr;
};

// `p`, or the point of the sphere of radius `bound` around `anchor` on the way to it
// when `p` is farther.
inline Vec3 within_bound(const Vec3& p, const Vec3& anchor, double bound)
{
  const Vec3 d = p - anchor;
  const double squared = squared_length(d);
  return squared > bound * bound ? anchor + (bound / std::sqrt(squared)) * d : p;
}

// The moves of a vertex update along the vertices' fitted normals (fitted_position()),
// from the points a Displacement_limit measures from (the anchors plus the untangling
// sums), the whole move of a vertex on a border: the automatic root mean square bound's
// measure (doc/algorithm.md, "Along the normals").
struct Normal_moves
{
  const std::vector<unsigned char>* on_border = nullptr; // per vertex (border_vertices()); none if null
  double sum_of_squares = 0; // over the free vertices
  double free_vertices = 0;

  // The root mean square of the moves, 0 without a free vertex.
  double rms() const { return free_vertices > 0 ? std::sqrt(sum_of_squares / free_vertices) : 0.0; }
};

// What one block of vertices of a vertex update gives: its largest squared move and its
// part of the Normal_moves.
struct Block_moves
{
  double largest_squared_move = 0;
  Normal_moves normal_moves;
};

// One Jacobi step of the vertex update: every new position from the old ones, with the
// tangential relaxation of `weights`, held within `limit`. Fixed vertices keep
// their position. The areas of `geometry` are those of `positions`. With a limit and
// `normal_moves` given, the squares of the free vertices' moves along their fitted
// normals go into `*normal_moves`, summed in fixed blocks of vertices added in order (the
// same on any number of threads); the whole moves of the vertices its `on_border` flags.
// Returns the largest distance a vertex moved.
template <typename ConcurrencyTag>
double fit_vertices_to_targets(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                               const std::vector<unsigned char>& is_fixed,
                               const Compressed_rows& vertex_faces, const Face_geometry& geometry,
                               const std::vector<Vec3>& targets, std::vector<Vec3>& new_positions,
                               const Vertex_update_weights& weights = {}, const Displacement_limit& limit = {},
                               Normal_moves* normal_moves = nullptr)
{
  new_positions.resize(positions.size());
  const bool measure = normal_moves && limit.anchors.points;
  const std::vector<Block_moves> blocks = values_of_fixed_blocks<ConcurrencyTag, Block_moves>(
    positions.size(), [&](std::size_t first, std::size_t last) {
      Block_moves block;
      for(std::size_t v = first; v < last; ++v)
      {
        Untangling_move* untangled = limit.untangling_moves && !is_fixed[v] ? &(*limit.untangling_moves)[v] : nullptr;
        Vec3 untangling_move, normal;
        new_positions[v] = is_fixed[v] ? positions[v]
                                       : fitted_position(positions[v], vertex_faces.row(v), triangles, positions,
                                                         geometry, targets, weights,
                                                         untangled ? &untangling_move : nullptr,
                                                         measure ? &normal : nullptr);
        if(limit.anchors.points)
        {
          Vec3 anchor = limit.anchors[v];
          if(untangled)
          {
            *untangled = Untangling_move::of(within_bound(untangled->vec() + untangling_move, Vec3{}, limit.bound));
            anchor += untangled->vec();
          }
          new_positions[v] = within_bound(new_positions[v], anchor, limit.bound);
          if(measure && !is_fixed[v])
          {
            const Vec3 move = new_positions[v] - anchor;
            const double along = dot(normal, move);
            block.normal_moves.sum_of_squares +=
              normal_moves->on_border && (*normal_moves->on_border)[v] ? squared_length(move) : along * along;
            block.normal_moves.free_vertices += 1;
          }
        }
        block.largest_squared_move =
          (std::max)(block.largest_squared_move, squared_length(new_positions[v] - positions[v]));
      }
      return block;
    });
  double largest_squared_move = 0;
  double sum_of_squares = 0, free_vertices = 0;
  for(const Block_moves& block : blocks)
  {
    largest_squared_move = (std::max)(largest_squared_move, block.largest_squared_move);
    sum_of_squares += block.normal_moves.sum_of_squares;
    free_vertices += block.normal_moves.free_vertices;
  }
  if(measure)
  {
    normal_moves->sum_of_squares = sum_of_squares;
    normal_moves->free_vertices = free_vertices;
  }
  return std::sqrt(largest_squared_move);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
