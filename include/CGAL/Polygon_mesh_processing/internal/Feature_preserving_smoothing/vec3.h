// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VEC3_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_VEC3_H

#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// A plain 3-vector of doubles: the hot loops work on flat arrays of these, not on
// kernel objects, so that they stay cheap whatever the kernel is.
struct Vec3
{
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3& operator+=(Vec3& a, const Vec3& b) { a = a + b; return a; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double squared_length(const Vec3& a) { return dot(a, a); }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline bool is_zero(const Vec3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

// A CGAL point or vector (anything with x(), y(), z()) as a Vec3.
template <typename PointOrVector>
Vec3 to_vec3(const PointOrVector& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// A sum or blend of unit normals shorter than this (times the total weight of the sum)
// has no usable direction.
constexpr double min_normal_length = 1e-12;

// Returns `v / |v|`, or the zero vector when `|v| <= min_length`: callers test
// `is_zero()` instead of dividing by a vanishing length.
inline Vec3 normalized_or_zero(const Vec3& v, double min_length)
{
  const double l = length(v);
  if(!(l > min_length))
    return Vec3{};
  return (1.0 / l) * v;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
