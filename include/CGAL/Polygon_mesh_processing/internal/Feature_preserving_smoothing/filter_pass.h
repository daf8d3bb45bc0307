// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One pass of a normal filter over all faces, and the automatic choice of sigma.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FILTER_PASS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FILTER_PASS_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The automatic sigma of eq. 11 is this multiple of the median feature measure of the
// non-degenerate faces (see doc/algorithm.md for the measurements behind it).
constexpr double automatic_sigma_factor = 0.75;

// eqs. 7-8 for every face.
template <typename ConcurrencyTag>
void compute_feature_measures(const Compressed_rows& neighbors, const std::vector<Vec3>& normals,
                              std::vector<double>& measures)
{
  measures.resize(normals.size());
  parallel_for<ConcurrencyTag>(normals.size(), [&](std::size_t first, std::size_t last) {
    std::vector<double> scratch;
    for(std::size_t i = first; i < last; ++i)
      measures[i] = feature_measure(i, neighbors.row(i), normals, scratch);
  });
}

// The rule for sigma when the user gives none: `automatic_sigma_factor` times the
// median of the feature measures of the faces with a normal (zero if there is none).
inline double automatic_sigma(const std::vector<double>& measures, const std::vector<Vec3>& normals)
{
  std::vector<double> values;
  values.reserve(measures.size());
  for(std::size_t i = 0; i < measures.size(); ++i)
    if(!is_zero(normals[i]))
      values.push_back(measures[i]);
  if(values.empty())
    return 0.0;
  const auto middle = values.begin() + (values.size() - 1) / 2;
  std::nth_element(values.begin(), middle, values.end());
  return automatic_sigma_factor * *middle;
}

// The filtered normal of every face by `filter`. The feature-weighted filter reads
// `sigma`, and writes the feature measure of every face into `measures` as it goes: one
// walk over each neighbourhood gives m, e and s (face_statistics()). Degenerate faces
// get a zero target.
template <typename ConcurrencyTag>
void filter_face_normals_pass(Normal_filter filter, const Compressed_rows& neighbors,
                              const Face_geometry& geometry, double sigma,
                              std::vector<double>& measures, std::vector<Vec3>& targets)
{
  const std::vector<Vec3>& normals = geometry.normals;
  targets.resize(normals.size());
  if(filter == Normal_filter::FEATURE_WEIGHTED)
    measures.resize(normals.size());
  parallel_for<ConcurrencyTag>(normals.size(), [&](std::size_t first, std::size_t last) {
    std::vector<Index> window;
    std::vector<double> scratch;
    for(std::size_t i = first; i < last; ++i)
    {
      const Index_span nb = neighbors.row(i);
      switch(filter)
      {
        case Normal_filter::MEAN:
          targets[i] = mean_normal(i, nb, normals, geometry.areas);
          break;
        case Normal_filter::NEAREST:
          targets[i] = nearest_normal(i, nb, normals);
          break;
        case Normal_filter::ANGLE_MEDIAN:
          targets[i] = angle_median_normal(i, nb, normals, window, scratch);
          break;
        case Normal_filter::FEATURE_WEIGHTED:
        {
          const Face_statistics statistics = face_statistics(i, nb, normals, geometry.areas, scratch);
          measures[i] = statistics.measure;
          targets[i] = feature_weighted_normal(statistics.mean, statistics.nearest, statistics.measure, sigma);
          break;
        }
      }
    }
  });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
