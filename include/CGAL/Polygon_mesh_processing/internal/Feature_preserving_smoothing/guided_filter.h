// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The guided normal filter of Zhang et al., "Guided mesh normal filtering" (Pacific
// Graphics 2015), over the package's 1-ring face neighbourhoods (doc/algorithm.md,
// "The guided filter"): a joint bilateral filter whose range weight compares guidance
// normals, each the mean normal of the most consistent patch that contains the face.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_GUIDED_FILTER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_GUIDED_FILTER_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compiler_pragmas.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <cmath>
#include <vector>

CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The range sigma of the guided filter when the user gives none: Zhang et al.'s value.
constexpr double guided_range_sigma = 0.35;

// Keeps the consistency of a patch without normal variation finite.
constexpr double patch_variation_floor = 1e-9;

// How consistent the normals of a patch are, and their mean (Zhang et al., eq. 3).
struct Patch_consistency
{
  double inconsistency = 0; // H(P): 0 for a flat patch, large across a feature
  Vec3 mean;                // the area-weighted mean normal of the patch, normalised
};

// Whether triangles `a` and `b` share an edge (two corners).
inline bool share_an_edge(const Triangle& a, const Triangle& b)
{
  int shared = 0;
  for(Index u : a)
    shared += int(u == b[0]) + int(u == b[1]) + int(u == b[2]);
  return shared >= 2;
}

// H(P) for the patch P = {T} + N(T) of face `i`: the largest normal difference over all
// pairs of P, times the largest over pairs of P that share an edge, divided by the sum
// over those (a relative total variation: one straight feature through P counts little
// against many noisy edges); and the mean normal of P. Degenerate faces are left out.
inline Patch_consistency patch_consistency(std::size_t i, Index_row neighbors,
                                           const std::vector<Triangle>& triangles, const Face_geometry& geometry,
                                           std::vector<Index>& patch)
{
  const std::vector<Vec3>& normals = geometry.normals;
  patch.clear();
  if(!is_zero(normals[i]))
    patch.push_back(Index(i));
  for(Index j : neighbors)
    if(!is_zero(normals[j]))
      patch.push_back(j);
  Patch_consistency result;
  Vec3 sum;
  // the largest differences as squares, their roots taken once (the square root is
  // monotonic and correctly rounded: the same bits as the largest root)
  double total_area = 0, largest_squared = 0, largest_across_edges_squared = 0, across_edges = 0;
  for(std::size_t a = 0; a < patch.size(); ++a)
  {
    const Index k = patch[a];
    sum += geometry.areas[k] * normals[k];
    total_area += geometry.areas[k];
    for(std::size_t b = a + 1; b < patch.size(); ++b)
    {
      const Index l = patch[b];
      const double squared = squared_length(normals[k] - normals[l]);
      largest_squared = (std::max)(largest_squared, squared);
      if(share_an_edge(triangles[k], triangles[l]))
      {
        largest_across_edges_squared = (std::max)(largest_across_edges_squared, squared);
        across_edges += std::sqrt(squared);
      }
    }
  }
  result.inconsistency = std::sqrt(largest_squared) * std::sqrt(largest_across_edges_squared) /
                         (across_edges + patch_variation_floor);
  result.mean = normalized_or_zero(sum, min_normal_length * total_area);
  return result;
}

// The guidance normal of face `i`: the mean normal of the most consistent of the patches
// of T and of its neighbours (the first of equals, in row order); zero for a degenerate face.
inline Vec3 guidance_normal(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                            const std::vector<Patch_consistency>& patches)
{
  if(is_zero(normals[i]))
    return Vec3{};
  const Patch_consistency* best = &patches[i];
  for(Index j : neighbors)
    if(!is_zero(normals[j]) && patches[j].inconsistency < best->inconsistency)
      best = &patches[j];
  return is_zero(best->mean) ? normals[i] : best->mean;
}

// Zhang et al., eq. 1: the joint bilateral normal of T with the guidance normals as range
// keys, so that the range weight compares guidance, not the noisy normals.
inline Vec3 guided_normal(std::size_t i, Index_row neighbors, const Face_geometry& geometry,
                          const std::vector<Vec3>& guidance, double sigma_spatial, double sigma_range)
{
  return joint_bilateral_normal(i, neighbors, geometry.normals, geometry.areas, geometry.centroids, guidance,
                                sigma_spatial, sigma_range);
}

// The arrays of a guided pass, kept between passes.
struct Guidance_buffers
{
  std::vector<Patch_consistency> patches;
  std::vector<Vec3> guidance;
};

// The guidance normal of every face into `buffers.guidance`: the consistency of every
// patch, then the mean normal of the most consistent patch around each face.
template <typename ConcurrencyTag>
void compute_guidance_normals(const std::vector<Triangle>& triangles, const Compressed_rows& neighbors,
                              const Face_geometry& geometry, Guidance_buffers& buffers)
{
  const std::size_t faces = geometry.normals.size();
  buffers.patches.resize(faces);
  buffers.guidance.resize(faces);
  parallel_for<ConcurrencyTag>(faces, [&](std::size_t first, std::size_t last) {
    std::vector<Index> patch;
    for(std::size_t i = first; i < last; ++i)
      buffers.patches[i] = patch_consistency(i, neighbors.row(i), triangles, geometry, patch);
  });
  parallel_for<ConcurrencyTag>(faces, [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i)
      buffers.guidance[i] = guidance_normal(i, neighbors.row(i), geometry.normals, buffers.patches);
  });
}

// One pass of the guided filter over every face: the guidance normals
// (compute_guidance_normals()), then the filtered normals into `targets`.
template <typename ConcurrencyTag>
void guided_filter_pass(const std::vector<Triangle>& triangles, const Compressed_rows& neighbors,
                        const Face_geometry& geometry, double sigma_spatial, double sigma_range,
                        Guidance_buffers& buffers, std::vector<Vec3>& targets)
{
  const std::size_t faces = geometry.normals.size();
  compute_guidance_normals<ConcurrencyTag>(triangles, neighbors, geometry, buffers);
  targets.resize(faces);
  parallel_for<ConcurrencyTag>(faces, [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i)
      targets[i] = guided_normal(i, neighbors.row(i), geometry, buffers.guidance, sigma_spatial, sigma_range);
  });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

CGAL_FPS_END_UNFUSED_ARITHMETIC

#endif
