// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_METRICS_H
#define FPSMOOTH_METRICS_H

#include "mesh_types.h"

#include <optional>
#include <string>

namespace fpsmooth {

double mean_edge_length(const Mesh& mesh);
double median_edge_length(const Mesh& mesh);
double bounding_box_diagonal(const Mesh& mesh);

// How far a result is from a reference with the same faces (matched by index).
struct Comparison
{
  double mean_normal_angle_degrees = 0; // mean over faces of the angle between face normals ("MSAE")
  std::size_t faces_compared = 0;       // faces where both normals exist
  std::size_t faces_flipped = 0;        // of those, faces whose normals are more than 90 degrees apart
  double ev = 0;                        // Sun et al. 2007: area-weighted RMS vertex-to-reference distance
  double ev_per_edge = 0;               // ev / mean edge length of the reference
  double ev_per_diagonal = 0;           // ev / bounding-box diagonal of the reference
  double hausdorff_per_diagonal = 0;    // symmetric Hausdorff distance / diagonal
  std::optional<double> volume_change;  // (V_result - V_reference) / V_reference, closed meshes only
};

// Compares `result` with `reference`. Throws std::invalid_argument when the face counts
// differ.
Comparison compare_meshes(const Mesh& reference, const Mesh& result);

std::string to_json(const Comparison& c);
std::string to_text(const Comparison& c);

} // namespace fpsmooth

#endif
