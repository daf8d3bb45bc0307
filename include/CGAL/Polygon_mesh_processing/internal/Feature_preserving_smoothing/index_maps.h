// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_INDEX_MAPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_INDEX_MAPS_H

#include <CGAL/boost/graph/named_params_helper.h>

#include <optional>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The user's vertex and face index maps, or CGAL's initialised defaults. CGAL gets a
// fresh pack holding only its own tag: a pack with the package's tags never reaches
// CGAL's functions.
template <typename TriangleMesh, typename NamedParameters>
auto vertex_index_map_of(const TriangleMesh& tmesh, const NamedParameters& np)
{
  return CGAL::get_initialized_vertex_index_map(
    tmesh, CGAL::parameters::vertex_index_map(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_index)));
}

template <typename TriangleMesh, typename NamedParameters>
auto face_index_map_of(const TriangleMesh& tmesh, const NamedParameters& np)
{
  return CGAL::get_initialized_face_index_map(
    tmesh, CGAL::parameters::face_index_map(CGAL::parameters::get_parameter(np, CGAL::internal_np::face_index)));
}

// The value of a numeric named parameter the caller gave, or an empty optional where it
// was left out or given as an empty `std::optional` (then the loop chooses it from the
// input).
template <typename Value>
std::optional<double> optional_parameter(const Value& value)
{
  return double(value);
}

template <typename T>
std::optional<double> optional_parameter(const std::optional<T>& value)
{
  return value ? std::optional<double>(double(*value)) : std::nullopt;
}

inline std::optional<double> optional_parameter(CGAL::internal_np::Param_not_found)
{
  return std::nullopt;
}

// The value of a named parameter the caller gave, or `fallback` where it was left out or
// given as an empty `std::optional`.
template <typename Value, typename Fallback>
Fallback parameter_or(const Value& value, const Fallback&)
{
  return Fallback(value);
}

template <typename T, typename Fallback>
Fallback parameter_or(const std::optional<T>& value, const Fallback& fallback)
{
  return value ? Fallback(*value) : fallback;
}

template <typename Fallback>
Fallback parameter_or(CGAL::internal_np::Param_not_found, const Fallback& fallback)
{
  return fallback;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
