// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The names of the normal filters, as the tool's --filter and the Python module's
// `filter` take them.
#ifndef FPSMOOTH_FILTER_NAMES_H
#define FPSMOOTH_FILTER_NAMES_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>

#include <map>
#include <string>

namespace fpsmooth {

inline const std::map<std::string, CGAL::Polygon_mesh_processing::Normal_filter>& filter_names()
{
  using CGAL::Polygon_mesh_processing::Normal_filter;
  static const std::map<std::string, Normal_filter> names = {{"feature", Normal_filter::FEATURE_WEIGHTED},
                                                             {"mean", Normal_filter::MEAN},
                                                             {"median", Normal_filter::ANGLE_MEDIAN},
                                                             {"nearest", Normal_filter::NEAREST},
                                                             {"bilateral", Normal_filter::BILATERAL},
                                                             {"guided", Normal_filter::GUIDED}};
  return names;
}

} // namespace fpsmooth

#endif
