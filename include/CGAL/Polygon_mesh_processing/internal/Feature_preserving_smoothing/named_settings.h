// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NAMED_SETTINGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NAMED_SETTINGS_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/index_maps.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/smoothing_loop.h>

#include <CGAL/Named_function_parameters.h>

#include <functional>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The tangential relaxation of the default call: over the quality benchmark's 45 cases
// it has 6% less error than none (geometric mean) and folds 2 to 10 times fewer faces
// (doc/results.md, "Tangential relaxation by default").
constexpr double default_tangential_smoothing = 0.02;

// The spread of the tangential relaxation along the features (`fps::along_features`):
// sin^2(20 degrees), so that the move across a crease whose sides' normals are 40 degrees
// apart is halved (doc/algorithm.md, "Tangential relaxation along the features").
constexpr double tangential_feature_spread = 0.116977778440511;

// Whether the default call's tangential relaxation keeps to the features: not yet, as it
// folds more faces near creases (doc/results.md, "Tangential relaxation along the
// features").
constexpr bool default_tangential_along_features = false;

// The tangential relaxation of the default call at folded faces (doc/results.md, "Fold
// untangling").
constexpr double default_fold_untangling = 0.25;

// Rounds of the residual-noise correction of the default call (doc/algorithm.md, "The
// residual-noise correction"); they stop once the result lies within the bound.
constexpr unsigned int default_residual_noise_corrections = 4;

// The residual-noise correction takes this many times the noise level read on the
// result for the clean surface's own reading: the loop flattens a clean coarse surface
// too, so the result reads less of it than the clean surface would (doc/algorithm.md,
// "The residual-noise correction").
constexpr double default_clean_surface_reading_factor = 1.5;

// The default call stops after the first iteration whose residual correlation reaches
// this (doc/algorithm.md, "The residual correlation stop"): 0 is a white residual, what
// the loop took away looking like noise no more.
constexpr double default_residual_correlation_stop = 0.0;

// The default call's curved-surface rerun multiplies the automatic sigma by this
// (doc/algorithm.md, "The curved-surface rerun").
constexpr double default_curved_surface_sigma_factor = 2.0;

// Whether the default call's curved-surface rerun weighs the low-pass filter against its
// result by the generalised cross-validation, its steps by the normal-error risk
// (doc/algorithm.md, "The low-pass candidate").
constexpr bool default_curved_surface_low_pass = true;

// Whether the default call's curved-surface rerun also follows a loop that ran every
// iteration short of both stops (doc/algorithm.md, "Loops that run every iteration").
constexpr bool default_curved_surface_rerun_at_iteration_limit = true;

// Whether the default call measures the moves along the vertex normals against the
// automatic root mean square bound (doc/algorithm.md, "Along the normals").
constexpr bool default_rms_bound_along_normals = true;

// Whether the default call's feature-weighted filter blends the mean with the near mean
// instead of eq. 9's nearest normal (doc/algorithm.md, "The near mean").
constexpr bool default_near_mean = true;

// Whether the default call raises its automatic bounds where the estimate read the noise
// low (doc/algorithm.md, "The white-residual bound raise").
constexpr bool default_white_residual_bound_raise = true;

// Whether the default call's residual correlation leaves out the faces by thin sheets
// (doc/algorithm.md, "Thin sheets in the residual correlation").
constexpr bool default_correlation_leaves_out_thin_sheets = true;

// Whether the default call runs the curvature-flow fallback where its loops took every
// move back (doc/algorithm.md, "The curvature-flow fallback").
constexpr bool default_curvature_flow_fallback = true;

// Whether the default call fairs the vertices by thin sheets from their input where its
// loops moved them beyond the noise (doc/algorithm.md, "Thin-sheet fairing").
constexpr bool default_thin_sheet_fairing = true;

// Whether the default call gives a closed result the input's enclosed volume back
// (doc/algorithm.md, "Volume restoration").
constexpr bool default_volume_restoration = true;

// Whether the default call's near mean gives way to the guidance normals at high noise
// (doc/algorithm.md, "Guidance normals at high noise").
constexpr bool default_high_noise_guidance = true;

// Whether the displacement bounds of the default call count the fold untangling's
// moves (doc/algorithm.md, "Fold untangling": they are left out, up to the vertex bound).
constexpr bool default_count_untangling_in_bounds = false;

// The settings of the smoothing loop that the named parameters `np` of a call of
// feature_preserving_smoothing() ask for (the property maps aside).
template <typename NamedParameters>
Smoothing_settings smoothing_settings_of(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Smoothing_settings settings;
  settings.iterations = parameter_or(get_parameter(np, internal_np::number_of_iterations), 30u);
  settings.filter = parameter_or(get_parameter(np, denoising_np::normal_filter), Normal_filter::FEATURE_WEIGHTED);
  settings.sigma = optional_parameter(get_parameter(np, denoising_np::sigma));
  settings.vertex_steps = parameter_or(get_parameter(np, denoising_np::vertex_update_iterations),
                                       default_vertex_update_iterations(settings.filter));
  settings.normal_passes = parameter_or(get_parameter(np, denoising_np::normal_filter_iterations),
                                        default_normal_filter_iterations(settings.filter));
  settings.spatial_sigma = optional_parameter(get_parameter(np, denoising_np::spatial_sigma));
  settings.tangential =
    parameter_or(get_parameter(np, denoising_np::tangential_smoothing), default_tangential_smoothing);
  settings.fold_untangling =
    parameter_or(get_parameter(np, denoising_np::fold_untangling), default_fold_untangling);
  settings.vertex_area_exponent = parameter_or(get_parameter(np, denoising_np::vertex_area_exponent),
                                               default_vertex_area_exponent(settings.filter));
  settings.tangential_feature_spread =
    parameter_or(get_parameter(np, denoising_np::tangential_along_features), default_tangential_along_features)
      ? tangential_feature_spread
      : 0.0;
  settings.range_sigma = optional_parameter(get_parameter(np, denoising_np::range_sigma));
  settings.displacement_bound = optional_parameter(get_parameter(np, denoising_np::displacement_bound));
  settings.rms_displacement_bound = optional_parameter(get_parameter(np, denoising_np::rms_displacement_bound));
  settings.untangling_in_bounds =
    parameter_or(get_parameter(np, denoising_np::count_untangling_in_bounds), default_count_untangling_in_bounds);
  settings.noise_corrections = parameter_or(get_parameter(np, denoising_np::residual_noise_correction),
                                           default_residual_noise_corrections);
  settings.clean_surface_reading = parameter_or(get_parameter(np, denoising_np::clean_surface_reading_factor),
                                                default_clean_surface_reading_factor);
  settings.correlation_stop = parameter_or(get_parameter(np, denoising_np::residual_correlation_stop),
                                           default_residual_correlation_stop);
  settings.curved_surface_sigma_factor = parameter_or(get_parameter(np, denoising_np::curved_surface_sigma_factor),
                                                     default_curved_surface_sigma_factor);
  settings.curved_surface_low_pass = parameter_or(get_parameter(np, denoising_np::curved_surface_low_pass),
                                                  default_curved_surface_low_pass);
  settings.curved_surface_rerun_at_iteration_limit =
    parameter_or(get_parameter(np, denoising_np::curved_surface_rerun_at_iteration_limit),
                 default_curved_surface_rerun_at_iteration_limit);
  settings.rms_bound_along_normals = parameter_or(get_parameter(np, denoising_np::rms_bound_along_normals),
                                                  default_rms_bound_along_normals);
  settings.near_mean = parameter_or(get_parameter(np, denoising_np::near_mean), default_near_mean);
  settings.white_residual_bound_raise = parameter_or(get_parameter(np, denoising_np::white_residual_bound_raise),
                                                     default_white_residual_bound_raise);
  settings.correlation_leaves_out_thin_sheets =
    parameter_or(get_parameter(np, denoising_np::correlation_leaves_out_thin_sheets),
                 default_correlation_leaves_out_thin_sheets);
  settings.curvature_flow_fallback =
    parameter_or(get_parameter(np, denoising_np::curvature_flow_fallback), default_curvature_flow_fallback);
  settings.thin_sheet_fairing =
    parameter_or(get_parameter(np, denoising_np::thin_sheet_fairing), default_thin_sheet_fairing);
  settings.high_noise_guidance =
    parameter_or(get_parameter(np, denoising_np::high_noise_guidance), default_high_noise_guidance);
  settings.volume_restoration =
    parameter_or(get_parameter(np, denoising_np::volume_restoration), default_volume_restoration);
  settings.tolerance = parameter_or(get_parameter(np, denoising_np::convergence_tolerance), 0.0);
  settings.want_measures =
    !parameters::is_default_parameter<NamedParameters, denoising_np::face_feature_measure_map_t>::value;
  settings.callback = choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  return settings;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
