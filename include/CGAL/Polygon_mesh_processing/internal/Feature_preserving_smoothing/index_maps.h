// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_INDEX_MAPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_INDEX_MAPS_H

#include <CGAL/boost/graph/named_params_helper.h>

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

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
