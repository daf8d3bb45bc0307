// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_FACE_FEATURE_MEASURE_H
#define CGAL_POLYGON_MESH_PROCESSING_FACE_FEATURE_MEASURE_H

#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/filter_pass.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/property_map_bridge.h>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief computes the feature measure s of every face (eqs. 7-8): the mean squared
/// deviation of the distances ||n_i - n_j|| to its neighbours' normals from their median.
///
/// s is near zero on smooth and flat parts, large where the neighbourhood straddles a
/// sharp edge or corner. For an even number of distances the median is the lower of the
/// two middle ones. A face without a neighbour with a normal, or without a normal, gets 0.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
/// \tparam FeatureMeasureMap a model of `WritablePropertyMap`, `face_descriptor` to `double`
///
/// \param neighborhoods the neighbourhoods, from `compute_face_neighborhoods()`
/// \param face_normals the normals n(S) (normalised before use)
/// \param feature_measures receives s for every face of `neighborhoods`
///
/// Complexity: linear in the total size of the neighbourhoods.
///
/// \pre `face_normals` holds a normal (null or not) for every face of `neighborhoods`
///
/// \sa `automatic_feature_sigma()`, `feature_weighted_filter_face_normals()`
template <typename TriangleMesh, typename FaceNormalMap, typename FeatureMeasureMap>
void compute_face_feature_measures(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                                   FaceNormalMap face_normals, FeatureMeasureMap feature_measures)
{
  namespace fps = internal::Feature_preserving_smoothing;
  const std::vector<fps::Vec3> normals = fps::read_face_normals(neighborhoods, face_normals);
  std::vector<double> measures;
  fps::compute_feature_measures<CGAL::Sequential_tag>(neighborhoods.rows(), normals, measures);
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    put(feature_measures, neighborhoods.face(i), measures[i]);
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief chooses sigma of eq. 11 from the feature measures: 0.75 times their median
/// over the faces with a non-null normal.
///
/// This is the rule `feature_preserving_smoothing()` applies to the input mesh when no
/// `sigma` is given; doc/algorithm.md shows the measurements behind it.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FeatureMeasureMap a model of `ReadablePropertyMap`, `face_descriptor` to `double`
/// \tparam FaceNormalMap a model of `ReadablePropertyMap`, `face_descriptor` to `Vector_3`
///
/// \param neighborhoods the faces, from `compute_face_neighborhoods()`
/// \param feature_measures s, from `compute_face_feature_measures()`
/// \param face_normals the normals the measures were computed from
///
/// \returns sigma; 0 when no face has a normal
///
/// Complexity: linear in the number of faces.
///
/// \pre `feature_measures` and `face_normals` hold a value for every face of `neighborhoods`
///
/// \sa `compute_face_feature_measures()`, `feature_preserving_smoothing()`
template <typename TriangleMesh, typename FeatureMeasureMap, typename FaceNormalMap>
double automatic_feature_sigma(const Face_neighborhoods<TriangleMesh>& neighborhoods,
                               FeatureMeasureMap feature_measures, FaceNormalMap face_normals)
{
  namespace fps = internal::Feature_preserving_smoothing;
  const std::vector<fps::Vec3> normals = fps::read_face_normals(neighborhoods, face_normals);
  std::vector<double> measures(neighborhoods.size());
  for(std::size_t i = 0; i < neighborhoods.size(); ++i)
    measures[i] = get(feature_measures, neighborhoods.face(i));
  return fps::automatic_sigma(measures, normals);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_FACE_FEATURE_MEASURE_H
