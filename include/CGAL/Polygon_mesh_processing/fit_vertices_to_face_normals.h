// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_FIT_VERTICES_TO_FACE_NORMALS_H
#define CGAL_POLYGON_MESH_PROCESSING_FIT_VERTICES_TO_FACE_NORMALS_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/property_map_bridge.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vertex_update.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/index_maps.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/working_mesh.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief moves the vertices of `faces` so that the faces' normals come closer to given
/// target normals (eqs. 4-6 of the paper, the simplified nonlinear diffusion of Ohtake
/// et al.).
///
/// Each step moves every free vertex P to P + (sum_T w(T) [PC . m(T)] m(T)) / sum_T w(T)
/// over its faces T, with C the centroid of T, m(T) its target normal and w(T) = A(T)^q its
/// area to the power q = `vertex_area_exponent` (1, the paper's A(T), by default): P moves
/// toward the plane through C orthogonal to m(T). All new positions are computed from the old
/// ones (a Jacobi step). Degenerate faces and faces with a null target take no part; a
/// vertex without any other face stays where it is.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
/// \tparam FaceRange a model of `Range` with value type `face_descriptor`
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam TargetNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param faces the faces whose vertices move; a vertex with a face outside stays fixed
/// \param tmesh the mesh
/// \param target_normals the target normal m(T) of every face of `faces` (normalised before use)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the number of Jacobi steps, all toward the same targets}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_area_exponent}
///     \cgalParamDescription{the exponent q of each face's area in its weight w(T) = A(T)^q}
///     \cgalParamType{double, at least 0}
///     \cgalParamDefault{`1`: the paper's eq. 5 (`feature_preserving_smoothing()`'s feature-weighted filter
///                       takes 3/4); `0` gives every face the same weight}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a model of `ReadWritePropertyMap` with `vertex_descriptor` as key and `Point_3` as value}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{a property map telling which vertices never move}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and `bool` as value}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map, face_index_map}
///     \cgalParamDescription{property maps giving each vertex and each face a unique index}
///     \cgalParamType{models of `ReadablePropertyMap` with `std::size_t` as value}
///     \cgalParamDefault{automatically indexed internal maps}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the largest distance a vertex moved in the last step
///
/// Complexity: linear in the number of faces per step.
///
/// \pre the faces of `faces` are triangles of `tmesh`, and `target_normals` holds a normal for each
///
/// \sa `feature_preserving_smoothing()`, `feature_weighted_filter_face_normals()`
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename TargetNormalMap, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_function_parameters<TargetNormalMap>>>
double fit_vertices_to_face_normals(const FaceRange& faces, TriangleMesh& tmesh, TargetNormalMap target_normals,
                                    const NamedParameters& np = parameters::default_values())
{
  namespace fps = internal::Feature_preserving_smoothing;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tmesh));
  auto vcm = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                              Static_boolean_property_map<vertex_descriptor, false>());
  const unsigned int steps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 1);
  fps::Vertex_update_weights weights;
  weights.area_exponent = fps::parameter_or(get_parameter(np, denoising_np::vertex_area_exponent), 1.0);
  const auto vim = fps::vertex_index_map_of(tmesh, np);
  const auto fim = fps::face_index_map_of(tmesh, np);

  const auto neighborhoods = compute_face_neighborhoods(faces, tmesh, parameters::face_index_map(fim));
  fps::Working_mesh<TriangleMesh> wm = fps::make_working_mesh(tmesh, neighborhoods.faces(), vpm, vcm, vim, fim);
  const std::vector<fps::Vec3> targets = fps::read_face_normals(neighborhoods, target_normals);

  fps::Face_geometry geometry;
  std::vector<fps::Vec3> new_positions;
  double largest_move = 0;
  for(unsigned int step = 0; step < steps; ++step)
  {
    fps::compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
    largest_move = fps::fit_vertices_to_targets<ConcurrencyTag>(wm.triangles, wm.positions, wm.is_fixed,
                                                                wm.vertex_faces, geometry, targets, new_positions,
                                                                weights);
    wm.positions.swap(new_positions);
  }
  fps::write_positions<TriangleMesh, decltype(vpm), typename GT::Point_3>(wm, vpm);
  return largest_move;
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief moves the vertices of all faces of `tmesh` to fit target normals; see the
/// overload with a face range for the details.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam TargetNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
/// \param tmesh the mesh
/// \param target_normals the target normal of every face
/// \param np optional named parameters, those of the overload with a face range
/// \returns the largest distance a vertex moved in the last step
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename TargetNormalMap,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<internal::is_named_function_parameters<NamedParameters>>>
double fit_vertices_to_face_normals(TriangleMesh& tmesh, TargetNormalMap target_normals,
                                    const NamedParameters& np = parameters::default_values())
{
  return fit_vertices_to_face_normals<ConcurrencyTag>(faces(tmesh), tmesh, target_normals, np);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_FIT_VERTICES_TO_FACE_NORMALS_H
