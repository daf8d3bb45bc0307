// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One pass of a normal filter over all faces, and the automatic choice of sigma.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FILTER_PASS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FILTER_PASS_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_statistics_block.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/median.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The automatic sigma of eq. 11 is this multiple of the median feature measure of the
// non-degenerate faces (see doc/algorithm.md for the measurements behind it).
constexpr double automatic_sigma_factor = 0.75;

// The automatic range sigma of the bilateral filter is this multiple of the median
// distance from a normal to the nearest one of its neighbourhood (doc/results.md).
constexpr double automatic_range_sigma_factor = 4.0;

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

// The feature measures of the faces with a normal.
inline std::vector<double> measures_of_faces_with_a_normal(const std::vector<double>& measures,
                                                           const std::vector<Vec3>& normals)
{
  std::vector<double> values;
  values.reserve(measures.size());
  for(std::size_t i = 0; i < measures.size(); ++i)
    if(!is_zero(normals[i]))
      values.push_back(measures[i]);
  return values;
}

// The rule for sigma when the user gives none: `automatic_sigma_factor` times the
// median of the feature measures of the faces with a normal (zero if there is none).
inline double automatic_sigma(const std::vector<double>& measures, const std::vector<Vec3>& normals)
{
  std::vector<double> values = measures_of_faces_with_a_normal(measures, normals);
  return values.empty() ? 0.0 : automatic_sigma_factor * lower_median(values);
}

// a / b for two quantiles of the feature measures: infinity when b is 0 and a is not, 0
// when both are.
inline double quantile_ratio(double a, double b)
{
  if(b > 0.0)
    return a / b;
  return a > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

// The feature tail (doc/algorithm.md, "The curved-surface rerun") of the faces with a
// normal: `ratio`, the 90th percentile of their feature measures over their median, and
// `rise`, the 95th percentile over the 90th. Where flat or gently curved patches meet at
// crisp creases, the faces along the creases hold the tail and the ratio is large; on a
// smoothly curved surface the measure spreads evenly over the faces and rises evenly into
// its tail. Where the creases' faces are fewer than a tenth of the faces, the 90th
// percentile falls on the patches, but the 95th or beyond on the creases: the tail rises
// steeply. Both 0 without faces.
struct Feature_tail
{
  double ratio = 0;
  double rise = 0;
};

inline Feature_tail feature_tail(const std::vector<double>& measures, const std::vector<Vec3>& normals)
{
  std::vector<double> values = measures_of_faces_with_a_normal(measures, normals);
  if(values.empty())
    return {};
  const double p95 = lower_quantile(values, 0.95);
  const double p90 = lower_quantile(values, 0.9);
  const double median = lower_median(values);
  return {quantile_ratio(p90, median), quantile_ratio(p95, p90)};
}

// The feature tail ratio of a result is read on at most this many faces, evenly spread
// (doc/algorithm.md, "The curved-surface rerun"): its percentiles are as good from them
// as from all, and on a scan of millions of faces the measures cost a filter pass.
constexpr std::size_t tail_ratio_sample_faces = std::size_t(1) << 18;

// feature_tail() of the faces 0, k, 2k, ... with their feature measures (eqs. 7-8)
// over `neighbors`, k the least stride that keeps them within `max_faces`: every face
// (the same bits as from compute_feature_measures()) when there are no more.
template <typename ConcurrencyTag>
Feature_tail sampled_feature_tail(const Compressed_rows& neighbors, const std::vector<Vec3>& normals,
                                  std::size_t max_faces = tail_ratio_sample_faces)
{
  const std::size_t n = normals.size();
  const std::size_t stride = (std::max<std::size_t>)(1, (n + max_faces - 1) / (std::max<std::size_t>)(1, max_faces));
  const std::size_t samples = (n + stride - 1) / stride;
  std::vector<double> measures(samples);
  std::vector<Vec3> sample_normals(samples);
  parallel_for<ConcurrencyTag>(samples, [&](std::size_t first, std::size_t last) {
    std::vector<double> scratch;
    for(std::size_t s = first; s < last; ++s)
    {
      const std::size_t t = s * stride;
      measures[s] = feature_measure(t, neighbors.row(t), normals, scratch);
      sample_normals[s] = normals[t];
    }
  });
  return feature_tail(measures, sample_normals);
}

// The mean distance between the centroid of a face and those of its neighbours, over
// all faces: the spatial sigma of the bilateral filter when the user gives none (Zheng
// et al. 2011 take the mean distance between adjacent centroids). Zero without pairs.
inline double mean_neighbor_centroid_distance(const Compressed_rows& neighbors, const Face_geometry& geometry)
{
  double total = 0;
  std::size_t pairs = 0;
  for(std::size_t i = 0; i < neighbors.number_of_rows(); ++i)
  {
    if(is_zero(geometry.normals[i]))
      continue;
    for(Index j : neighbors.row(i))
      if(!is_zero(geometry.normals[j]))
      {
        total += length(geometry.centroids[j] - geometry.centroids[i]);
        ++pairs;
      }
  }
  return pairs == 0 ? 0.0 : total / double(pairs);
}

// The median over the faces with a normal of |n(T) - e(T)|, the distance from each
// normal to the nearest one of its neighbourhood (eq. 9): a noise estimate that features
// do not inflate, since a face beside a sharp edge still has neighbours on its own side.
inline double median_nearest_normal_distance(const Compressed_rows& neighbors, const std::vector<Vec3>& normals)
{
  std::vector<double> values;
  values.reserve(normals.size());
  for(std::size_t i = 0; i < normals.size(); ++i)
    if(!is_zero(normals[i]))
      values.push_back(length(nearest_normal(i, neighbors.row(i), normals) - normals[i]));
  return values.empty() ? 0.0 : lower_median(values);
}

// The thin-sheet flags (spans_a_thin_sheet()) of every face at the unit `normals`, alone:
// the flags the feature-weighted pass gives as it walks the neighbourhoods, for the
// thin-sheet fairing, which reads them on a result. A face with a zero normal spans none.
template <typename ConcurrencyTag>
std::vector<unsigned char> thin_sheet_faces(const Compressed_rows& neighbors, const std::vector<Vec3>& normals)
{
  std::vector<unsigned char> flags(normals.size(), 0);
  parallel_for<ConcurrencyTag>(normals.size(), [&](std::size_t first, std::size_t last) {
    std::vector<double> distances;
    for(std::size_t i = first; i < last; ++i)
    {
      if(is_zero(normals[i]))
        continue;
      distances.clear();
      for(Index j : neighbors.row(i))
        if(!is_zero(normals[j]))
          distances.push_back(length(normals[i] - normals[j]));
      flags[i] = spans_a_thin_sheet(neighbors.row(i), normals, distances.data(), distances.size()) ? 1 : 0;
    }
  });
  return flags;
}

// eqs. 10-11 for the faces of blocks [first_block, last_block) of statistics_lanes faces:
// filtered_face() a block at a time (filtered_faces_block()), the last, partial block
// face by face, the feature side by `side`. Which faces go through a block depends on
// their numbers only, never on how the range was split between threads. The measures
// go into `measures`, the fold flags into `folded` and the thin-sheet flags
// (spans_a_thin_sheet()) into `sheets` when they are not null. The feature side is
// blended with the faces' guidance normals of `guidance` when it has them.
inline void feature_weighted_normals(std::size_t first_block, std::size_t last_block,
                                     const Compressed_rows& neighbors, const Face_geometry& geometry,
                                     double sigma, Feature_side side, std::vector<double>* measures,
                                     std::vector<unsigned char>* folded, std::vector<Vec3>& targets,
                                     std::vector<unsigned char>* sheets = nullptr, Guidance_blend guidance = {})
{
  std::vector<double> overflow;
  Filtered_face filtered[statistics_lanes];
  const std::size_t faces = geometry.normals.size();
  for(std::size_t b = first_block; b < last_block; ++b)
  {
    const std::size_t first = b * statistics_lanes;
    const std::size_t block = (std::min)(statistics_lanes, faces - first);
    if(block == statistics_lanes)
      filtered_faces_block(first, neighbors, geometry.normals, geometry.areas, overflow, side, sigma, filtered,
                           sheets != nullptr, guidance);
    else
      for(std::size_t l = 0; l < block; ++l)
        filtered[l] = filtered_face(first + l, neighbors.row(first + l), geometry.normals, geometry.areas, overflow,
                                    side, sigma, sheets != nullptr, guidance);
    for(std::size_t l = 0; l < block; ++l)
    {
      if(measures)
        (*measures)[first + l] = filtered[l].measure;
      if(folded)
        (*folded)[first + l] = filtered[l].folded ? 1 : 0;
      if(sheets)
        (*sheets)[first + l] = filtered[l].across_sheet ? 1 : 0;
      targets[first + l] = filtered[l].target;
    }
  }
}

// The filtered normal of every face by `filter`, with the sigmas of `sigmas` (eq. 11's
// `sigma`, the bilateral filter's `spatial_sigma` and `range_sigma`). The feature-weighted
// filter reads `sigmas.sigma`, blends with `side` on the feature side of eq. 10, and
// writes the feature measure of every face into `measures` (when not null) as it goes:
// one walk over each neighbourhood gives m, e and s (face_statistics()), and the flags
// of flag_folded_faces() into `folded` and those of spans_a_thin_sheet() into `sheets`
// (when not null; the other filters leave them alone). Degenerate faces get a zero target.
// The feature-weighted filter blends its feature side with the guidance normals of
// `guidance` when it has them.
template <typename ConcurrencyTag>
void filter_face_normals_pass(Normal_filter filter, const Compressed_rows& neighbors,
                              const Face_geometry& geometry, const Feature_preserving_smoothing_result& sigmas,
                              Feature_side side, std::vector<double>* measures, std::vector<unsigned char>* folded,
                              std::vector<Vec3>& targets, std::vector<unsigned char>* sheets = nullptr,
                              Guidance_blend guidance = {})
{
  const std::vector<Vec3>& normals = geometry.normals;
  targets.resize(normals.size());
  if(filter == Normal_filter::FEATURE_WEIGHTED)
  {
    if(measures)
      measures->resize(normals.size());
    if(folded)
      folded->resize(normals.size());
    if(sheets)
      sheets->resize(normals.size());
    const std::size_t blocks = (normals.size() + statistics_lanes - 1) / statistics_lanes;
    parallel_for<ConcurrencyTag>(blocks, [&](std::size_t first, std::size_t last) {
      feature_weighted_normals(first, last, neighbors, geometry, sigmas.sigma, side, measures, folded, targets, sheets,
                               guidance);
    });
    return;
  }
  parallel_for<ConcurrencyTag>(normals.size(), [&](std::size_t first, std::size_t last) {
    std::vector<Index> window;
    std::vector<double> scratch;
    for(std::size_t i = first; i < last; ++i)
    {
      const Index_row nb = neighbors.row(i);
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
        case Normal_filter::FEATURE_WEIGHTED: // above
          break;
        case Normal_filter::BILATERAL:
          targets[i] = bilateral_normal(i, nb, normals, geometry.areas, geometry.centroids, sigmas.spatial_sigma,
                                        sigmas.range_sigma);
          break;
        case Normal_filter::GUIDED: // guided_filter_pass(), which reads the triangles too
          CGAL_assertion_msg(false, "the guided filter runs in guided_filter_pass()");
          break;
      }
    }
  });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
