// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One call of PMP::feature_preserving_smoothing() from plain values, shared by the tool
// and the Python module, so that both give the library's result for the same request.
#ifndef FPSMOOTH_SMOOTHING_REQUEST_H
#define FPSMOOTH_SMOOTHING_REQUEST_H

#include "mesh_types.h"
#include "working_copy.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#include <functional>
#include <optional>
#include <vector>

namespace fpsmooth {

// What a caller asks of the library; every value left empty is the library's to choose
// (it reaches the library as an empty optional, never as a stand-in value).
struct Smoothing_request
{
  std::optional<unsigned int> iterations, normal_passes, vertex_steps, noise_corrections;
  std::optional<CGAL::Polygon_mesh_processing::Normal_filter> filter;
  std::optional<double> sigma, spatial_sigma, range_sigma, tangential, fold_untangling, vertex_area_exponent,
    tolerance, displacement_bound, rms_displacement_bound, clean_surface_reading, correlation_stop,
    curved_surface_sigma_factor;
  std::optional<bool> count_untangling_in_bounds, curved_surface_low_pass, curved_surface_rerun_at_iteration_limit,
    rms_bound_along_normals, near_mean, tangential_along_features, white_residual_bound_raise,
    correlation_leaves_out_thin_sheets, curvature_flow_fallback, thin_sheet_fairing, high_noise_guidance,
    volume_restoration;
  std::optional<double> sharp_angle;      // the edges detect_sharp_edges() finds at this angle are constrained
  std::vector<bool> constrained_vertices; // by vertex index; empty: none
  std::vector<bool> faces;                // the faces to smooth, by face index; empty: all of them
  int threads = 1;                        // 1: sequential, 0: all cores, k: at most k threads
  std::function<bool(double)> callback;   // told the fraction done after each iteration
};

// Smooths `mesh` as `request` says.
CGAL::Polygon_mesh_processing::Feature_preserving_smoothing_result smooth(Mesh& mesh, const Smoothing_request& request);

// Smooths the points of `input`, a clean oriented manifold triangle mesh, as smooth()
// smooths the mesh made of it, to the same bits, without building that mesh. Every face
// is smoothed and no edge constrained: `request.faces` and `request.sharp_angle` are
// not read (the caller takes the mesh path for them).
CGAL::Polygon_mesh_processing::Feature_preserving_smoothing_result smooth(Triangle_input& input,
                                                                          const Smoothing_request& request);

} // namespace fpsmooth

#endif
