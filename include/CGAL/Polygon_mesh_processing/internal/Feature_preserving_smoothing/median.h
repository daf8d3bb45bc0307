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

// The lower median of `values` (the element of rank (n - 1) / 2), reordering them.
// \pre `values` is not empty
inline double lower_median(std::vector<double>& values)
{
  const auto middle = values.begin() + (values.size() - 1) / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
