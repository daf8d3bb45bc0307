// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The face-normal filters of the paper over 1-ring face neighbourhoods, as building
// blocks over property maps.

#ifndef CGAL_POLYGON_MESH_PROCESSING_FACE_NORMAL_FILTERS_H
#define CGAL_POLYGON_MESH_PROCESSING_FACE_NORMAL_FILTERS_H

#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/property_map_bridge.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes the area-weighted mean normal m(T) of every face's neighbourhood,
/// T included, normalised (eqs. 2-3, with w(S) = 1).
///
/// A face whose normal is null gets the null vector; a face whose neighbours' normals
/// cancel out keeps its own normal.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FilteredNormalMap a model of `WritablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tmesh the mesh, read for the face areas A(S)
/// \param neighborhoods the neighbourhoods, from `compute_face_neighborhoods()`
/// \param face_normals the normals n(S), e.g. from `compute_face_normals()`
/// \param filtered_normals receives m(T) for every face of `neighborhoods`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and `Point_3` as value}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Complexity: linear in the total size of the neighbourhoods.
///
/// \pre `neighborhoods` was computed from `tmesh`; `face_normals` holds a normal for each of its faces
///
/// \sa `feature_preserving_smoothing()`, `feature_weighted_filter_face_normals()`
template <typename TriangleMesh, typename FaceNormalMap, typename FilteredNormalMap,
          typename NamedParameters = parameters::Default_named_parameters>
void mean_filter_face_normals(const TriangleMesh& tmesh, const Face_neighborhoods<TriangleMesh>& neighborhoods,
                              FaceNormalMap face_normals, FilteredNormalMap filtered_normals,
                              const NamedParameters& np = parameters::default_values())
{
  namespace fps = internal::Feature_preserving_smoothing;
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tmesh));
  const fps::Face_geometry geometry = fps::read_face_geometry(neighborhoods, tmesh, vpm);
  fps::filter_each_face(neighborhoods, face_normals, filtered_normals,
                        [&](std::size_t i, fps::Index_row nb, const std::vector<fps::Vec3>& normals) {
                          return fps::mean_normal(i, nb, normals, geometry.areas);
                        });
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes the bilateral filter of Zheng et al. 2011 ("Bilateral normal filtering
/// for mesh denoising", the local scheme) of every face's normal: the normals n(S) of T
/// and its neighbourhood, weighted by A(S) exp(-|c(S) - c(T)|^2 / (2 spatial_sigma^2))
/// exp(-|n(S) - n(T)|^2 / (2 range_sigma^2)) for the centroids c, normalised.
///
/// A neighbour across an edge sharper than about 2 `range_sigma` (in distance between
/// unit normals) weighs nearly nothing, so the filter averages within the sides of a
/// feature and not across it. A face whose normal is null gets the null vector; a face
/// whose weighted sum vanishes keeps its own normal.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FilteredNormalMap a model of `WritablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tmesh the mesh, read for the face areas and centroids
/// \param neighborhoods the neighbourhoods, from `compute_face_neighborhoods()`
/// \param face_normals the normals n(S), e.g. from `compute_face_normals()`
/// \param filtered_normals receives the filtered normal of every face of `neighborhoods`
/// \param spatial_sigma the sigma of the centroid-distance weight, in the mesh's units
/// \param range_sigma the sigma of the normal-difference weight
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and `Point_3` as value}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Complexity: linear in the total size of the neighbourhoods, one `exp` per neighbour.
///
/// \pre `neighborhoods` was computed from `tmesh`; `face_normals` holds a normal for each of its
///      faces; `spatial_sigma > 0` and `range_sigma > 0`
///
/// \sa `feature_preserving_smoothing()` with `Normal_filter::BILATERAL`, `mean_filter_face_normals()`
template <typename TriangleMesh, typename FaceNormalMap, typename FilteredNormalMap,
          typename NamedParameters = parameters::Default_named_parameters>
void bilateral_filter_face_normals(const TriangleMesh& tmesh, const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                   FaceNormalMap face_normals, FilteredNormalMap filtered_normals,
                                   double spatial_sigma, double range_sigma,
                                   const NamedParameters& np = parameters::default_values())
{
  namespace fps = internal::Feature_preserving_smoothing;
  CGAL_precondition(spatial_sigma > 0 && range_sigma > 0);
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tmesh));
  const fps::Face_geometry geometry = fps::read_face_geometry(neighborhoods, tmesh, vpm);
  fps::filter_each_face(neighborhoods, face_normals, filtered_normals,
                        [&](std::size_t i, fps::Index_row nb, const std::vector<fps::Vec3>& normals) {
                          return fps::bilateral_normal(i, nb, normals, geometry.areas, geometry.centroids,
                                                       spatial_sigma, range_sigma);
                        });
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief finds, for every face T, the normal e(T) among its neighbours' that is nearest
/// to its own (eq. 9): the min filter that keeps corners.
///
/// T itself is not a candidate; a face without a neighbour with a normal keeps its own.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FilteredNormalMap a model of `WritablePropertyMap`, `face_descriptor` to `Vector_3`
///
/// \param neighborhoods the neighbourhoods, from `compute_face_neighborhoods()`
/// \param face_normals the normals n(S)
/// \param filtered_normals receives e(T) for every face of `neighborhoods`
///
/// Complexity: linear in the total size of the neighbourhoods.
///
/// \pre `face_normals` holds a normal for every face of `neighborhoods`
///
/// \sa `mean_filter_face_normals()`, `feature_weighted_filter_face_normals()`
template <typename TriangleMesh, typename FaceNormalMap, typename FilteredNormalMap>
void nearest_filter_face_normals(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                 FaceNormalMap face_normals, FilteredNormalMap filtered_normals)
{
  namespace fps = internal::Feature_preserving_smoothing;
  fps::filter_each_face(neighborhoods, face_normals, filtered_normals, &fps::nearest_normal);
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes, for every face T, the angle median of the normals of T and its
/// neighbourhood (eq. 1): the member with the least sum of angles to all the others.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FilteredNormalMap a model of `WritablePropertyMap`, `face_descriptor` to `Vector_3`
///
/// \param neighborhoods the neighbourhoods, from `compute_face_neighborhoods()`
/// \param face_normals the normals n(S)
/// \param filtered_normals receives the median normal of every face of `neighborhoods`
///
/// Complexity: O(k^2) per face for neighbourhoods of k faces.
///
/// \pre `face_normals` holds a normal for every face of `neighborhoods`
///
/// \sa `mean_filter_face_normals()`, `feature_preserving_smoothing()` with `Normal_filter::ANGLE_MEDIAN`
template <typename TriangleMesh, typename FaceNormalMap, typename FilteredNormalMap>
void angle_median_filter_face_normals(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                      FaceNormalMap face_normals, FilteredNormalMap filtered_normals)
{
  namespace fps = internal::Feature_preserving_smoothing;
  std::vector<fps::Index> window;
  std::vector<double> angle_sums;
  fps::filter_each_face(neighborhoods, face_normals, filtered_normals,
                        [&](std::size_t i, fps::Index_row nb, const std::vector<fps::Vec3>& normals) {
                          return fps::angle_median_normal(i, nb, normals, window, angle_sums);
                        });
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief blends, for every face, the mean normal m and the nearest normal e by the
/// feature weight W(s) = exp(-s^2 / (2 sigma^2)) and normalises (eqs. 10-11).
///
/// Where the blend vanishes (m and e opposite with W = 1/2), e is kept.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam MeanNormalMap, NearestNormalMap models of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FeatureMeasureMap a model of `ReadablePropertyMap`, `face_descriptor` to `double`
/// \tparam FilteredNormalMap a model of `WritablePropertyMap`, `face_descriptor` to `Vector_3`
///
/// \param neighborhoods the faces to blend, from `compute_face_neighborhoods()`
/// \param mean_normals m, from `mean_filter_face_normals()`
/// \param nearest_normals e, from `nearest_filter_face_normals()`
/// \param feature_measures s, from `compute_face_feature_measures()`
/// \param sigma sigma of eq. 11, e.g. from `automatic_feature_sigma()`; 0 keeps m only where s = 0
/// \param filtered_normals receives the blended normal of every face
///
/// Complexity: linear in the number of faces.
///
/// \pre `sigma` >= 0; the maps hold a value for every face of `neighborhoods`
///
/// \sa `mean_filter_face_normals()`, `nearest_filter_face_normals()`,
///     `compute_face_feature_measures()`, `automatic_feature_sigma()`
template <typename TriangleMesh, typename MeanNormalMap, typename NearestNormalMap,
          typename FeatureMeasureMap, typename FilteredNormalMap>
void feature_weighted_filter_face_normals(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                          MeanNormalMap mean_normals, NearestNormalMap nearest_normals,
                                          FeatureMeasureMap feature_measures, double sigma,
                                          FilteredNormalMap filtered_normals)
{
  namespace fps = internal::Feature_preserving_smoothing;
  const std::vector<fps::Vec3> means = fps::read_face_normals(neighborhoods, mean_normals);
  const std::vector<fps::Vec3> nearests = fps::read_face_normals(neighborhoods, nearest_normals);
  std::vector<fps::Vec3> result(neighborhoods.size());
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    result[i] = fps::feature_weighted_normal(means[i], nearests[i],
                                             get(feature_measures, neighborhoods.face(i)), sigma);
  fps::write_face_vectors(neighborhoods, result, filtered_normals);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_FACE_NORMAL_FILTERS_H
