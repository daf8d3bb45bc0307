// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FOLD_UNTANGLING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FOLD_UNTANGLING_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compiler_pragmas.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <vector>

CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// Fold untangling (doc/algorithm.md, "Fold untangling"). Noise in random directions
// turns triangles over: a vertex pushed sideways past the opposite edge of one of its
// triangles flips that triangle in the tangent plane. The feature-aware filters keep
// such a normal (it looks like a feature), and moving vertices along normals (eqs. 4-5)
// can flatten the triangle but never turn it back. So the loop
//   1. flags the folded faces,
//   2. gives each its neighbours' consensus as its target, and
//   3. relaxes the vertices of folded faces tangentially with a larger weight, which
//      moves them back inside their 1-ring.

inline std::size_t count_folded_faces(const std::vector<unsigned char>& folded)
{
  return std::size_t(std::count(folded.begin(), folded.end(), 1));
}

// Step 1: flags every face is_folded_against() its neighbourhood (normal_filters.h),
// summing as face_statistics() sums, so the flags are the ones the feature-weighted
// pass gives along with its statistics (the loop takes them from there for that filter,
// from here for the others). Returns the number of folded faces. (The variants tried
// and not kept are in doc/algorithm.md.)
template <typename ConcurrencyTag>
std::size_t flag_folded_faces(const Compressed_rows& neighbors, const Face_geometry& geometry,
                              std::vector<unsigned char>& folded)
{
  folded.resize(neighbors.number_of_rows());
  parallel_for<ConcurrencyTag>(neighbors.number_of_rows(), [&](std::size_t first, std::size_t last) {
    for(std::size_t t = first; t < last; ++t)
    {
      const Vec3& n = geometry.normals[t];
      Vec3 sum = geometry.areas[t] * n;
      for(Index u : neighbors.row(t))
        if(!is_zero(geometry.normals[u]))
          sum += geometry.areas[u] * geometry.normals[u];
      folded[t] = is_folded_against(n, geometry.areas[t], sum);
    }
  });
  return count_folded_faces(folded);
}

// Step 2: the target of every folded face becomes the unit area-weighted mean of the
// targets of its neighbours that are not folded (it stays when there is none, or when
// they cancel). Only folded targets change and only unfolded ones are read, so the
// result does not depend on the order or the threads.
template <typename ConcurrencyTag>
void give_folded_faces_their_neighbors_target(const Compressed_rows& neighbors, const Face_geometry& geometry,
                                              const std::vector<unsigned char>& folded, std::vector<Vec3>& targets)
{
  parallel_for<ConcurrencyTag>(neighbors.number_of_rows(), [&](std::size_t first, std::size_t last) {
    for(std::size_t t = first; t < last; ++t)
    {
      if(!folded[t])
        continue;
      Vec3 consensus;
      double total_area = 0.0;
      for(Index u : neighbors.row(t))
      {
        if(folded[u] || is_zero(targets[u]))
          continue;
        consensus += geometry.areas[u] * targets[u];
        total_area += geometry.areas[u];
      }
      const Vec3 unit = normalized_or_zero(consensus, min_normal_length * total_area);
      if(!is_zero(unit))
        targets[t] = unit;
    }
  });
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

CGAL_FPS_END_UNFUSED_ARITHMETIC

#endif
