// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_FACE_NEIGHBORHOODS_H
#define CGAL_POLYGON_MESH_PROCESSING_FACE_NEIGHBORHOODS_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_fans.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/index_maps.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// The 1-ring face neighbourhoods N(T) of a set of triangles (section 2.1 of the paper):
/// for every triangle T, the triangles of the set that share at least one vertex with
/// T, T itself excluded. Faces are numbered 0 .. `size()`-1 in the order of the range
/// they were computed from; `neighbors(i)` lists these numbers, in increasing order.
/// Made by `compute_face_neighborhoods()`.
///
/// \tparam TriangleMesh a model of `FaceGraph`
template <typename TriangleMesh>
class Face_neighborhoods
{
public:
  /// the face type of `TriangleMesh`
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// the number of a face in the set (an unsigned integer)
  using Index = internal::Feature_preserving_smoothing::Index;
  /// a random-access range of `Index`, with `begin()`, `end()`, `size()` and `operator[]` (a view; the
  /// indices are stored in 16 bits where they fit, so it is not contiguous in memory)
  using Index_range = internal::Feature_preserving_smoothing::Index_row;

  /// \returns the number of faces in the set
  std::size_t size() const { return faces_.size(); }
  /// \param i a face number, less than `size()`
  /// \returns the face numbered `i`
  face_descriptor face(std::size_t i) const { return faces_[i]; }
  /// \param i a face number, less than `size()`
  /// \returns the numbers of the faces of N(T) for T = `face(i)`, T excluded, in increasing order
  Index_range neighbors(std::size_t i) const { return rows_.row(i); }

  /// \cond SKIP_IN_MANUAL
  Face_neighborhoods(std::vector<face_descriptor> faces,
                     internal::Feature_preserving_smoothing::Compressed_rows rows)
    : faces_(std::move(faces)), rows_(std::move(rows))
  {}
  const std::vector<face_descriptor>& faces() const { return faces_; }
  const internal::Feature_preserving_smoothing::Compressed_rows& rows() const { return rows_; }
  /// \endcond

private:
  std::vector<face_descriptor> faces_;
  internal::Feature_preserving_smoothing::Compressed_rows rows_;
};

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes the 1-ring face neighbourhood N(T) of every triangle T of `faces`:
/// the triangles of `faces` that share a vertex with T.
///
/// Around each vertex of T, the neighbourhood stops at constrained edges, so normals
/// are never averaged across a feature line that the user marked. It is computed once
/// and reused by every normal filter and every iteration.
///
/// \tparam FaceRange a model of `Range` with value type `face_descriptor`
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param faces the triangles whose neighbourhoods are computed; neighbours are taken
///              from this range only. Faces of degree other than three are skipped.
/// \param tmesh the mesh `faces` belong to
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{a property map telling which edges no neighbourhood crosses}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `bool` as value}
///     \cgalParamDefault{no edge is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map giving each face of `tmesh` a unique index in `[0, num_faces(tmesh))`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and `std::size_t` as value}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the neighbourhoods, faces numbered in the order of `faces`
///
/// Complexity: linear in the sum over faces of the neighbourhood sizes (about 13 per
/// face on a regular mesh), plus a sort of each neighbourhood.
///
/// \pre the faces of `faces` are faces of `tmesh`
///
/// \sa `feature_preserving_smoothing()`, `mean_filter_face_normals()`, `compute_face_feature_measures()`
template <typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_function_parameters<TriangleMesh>>>
Face_neighborhoods<TriangleMesh>
compute_face_neighborhoods(const FaceRange& faces, const TriangleMesh& tmesh,
                           const NamedParameters& np = parameters::default_values())
{
  using namespace internal::Feature_preserving_smoothing;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                              Static_boolean_property_map<edge_descriptor, false>());
  const auto fim = face_index_map_of(tmesh, np);

  std::vector<face_descriptor> triangles;
  for(face_descriptor f : faces)
    if(degree(f, tmesh) == 3)
      triangles.push_back(f);

  const std::vector<std::size_t> position = positions_in_list(tmesh, fim, triangles);
  auto face_position = [&](face_descriptor f) { return position[get(fim, f)]; };

  Compressed_rows rows;
  std::vector<Index> neighbours;
  for(std::size_t i = 0; i < triangles.size(); ++i)
  {
    neighbours.clear();
    for(auto h : halfedges_around_face(halfedge(triangles[i], tmesh), tmesh))
      collect_fan_around_target(h, tmesh, ecm, face_position, neighbours);
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    neighbours.erase(std::remove(neighbours.begin(), neighbours.end(), Index(i)), neighbours.end());
    rows.push_row(neighbours.begin(), neighbours.end());
  }
  return Face_neighborhoods<TriangleMesh>(std::move(triangles), std::move(rows));
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes the 1-ring face neighbourhoods of all faces of `tmesh`; see the
/// overload with a face range for the details.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param tmesh the mesh
/// \param np optional named parameters: `edge_is_constrained_map`, `face_index_map`, as
///        in the overload with a face range
/// \returns the neighbourhoods of every triangle of `tmesh`, in the order of `faces(tmesh)`
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<internal::is_named_function_parameters<NamedParameters>>>
Face_neighborhoods<TriangleMesh>
compute_face_neighborhoods(const TriangleMesh& tmesh,
                           const NamedParameters& np = parameters::default_values())
{
  return compute_face_neighborhoods(faces(tmesh), tmesh, np);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_FACE_NEIGHBORHOODS_H
