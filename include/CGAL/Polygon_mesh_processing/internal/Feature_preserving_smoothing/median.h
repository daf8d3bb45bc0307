// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_MEDIAN_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_MEDIAN_H

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The element of rank floor(q (n - 1)) of `values` (q in [0, 1]), reordering them.
// \pre `values` is not empty
inline double lower_quantile(std::vector<double>& values, double q)
{
  const auto rank = values.begin() + std::size_t(q * double(values.size() - 1));
  std::nth_element(values.begin(), rank, values.end());
  return *rank;
}

// The lower median of `values` (the element of rank (n - 1) / 2), reordering them.
// \pre `values` is not empty
inline double lower_median(std::vector<double>& values)
{
  return lower_quantile(values, 0.5);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
