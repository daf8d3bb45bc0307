// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "smoothing_request.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/named_settings.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <memory>

namespace fpsmooth {

namespace PMP = CGAL::Polygon_mesh_processing;
namespace fps = CGAL::Polygon_mesh_processing::internal::Feature_preserving_smoothing;

namespace {

template <typename ConcurrencyTag, typename NamedParameters>
PMP::Feature_preserving_smoothing_result smooth_faces(Mesh& mesh, const std::vector<bool>& chosen,
                                                      const NamedParameters& np)
{
  if(chosen.empty())
    return PMP::feature_preserving_smoothing<ConcurrencyTag>(mesh, np);
  std::vector<Mesh::Face_index> faces;
  for(std::size_t j = 0; j < chosen.size(); ++j)
    if(chosen[j])
      faces.push_back(Mesh::Face_index(Mesh::size_type(j)));
  return PMP::feature_preserving_smoothing<ConcurrencyTag>(faces, mesh, np);
}

// The named parameters of the request's values (the property maps aside).
auto named_parameters(const Smoothing_request& r)
{
  return PMP::denoising_parameters::number_of_iterations(r.iterations)
    .normal_filter(r.filter)
    .sigma(r.sigma)
    .normal_filter_iterations(r.normal_passes)
    .spatial_sigma(r.spatial_sigma)
    .range_sigma(r.range_sigma)
    .tangential_smoothing(r.tangential)
    .fold_untangling(r.fold_untangling)
    .vertex_area_exponent(r.vertex_area_exponent)
    .vertex_update_iterations(r.vertex_steps)
    .convergence_tolerance(r.tolerance)
    .displacement_bound(r.displacement_bound)
    .rms_displacement_bound(r.rms_displacement_bound)
    .count_untangling_in_bounds(r.count_untangling_in_bounds)
    .residual_noise_correction(r.noise_corrections)
    .clean_surface_reading_factor(r.clean_surface_reading)
    .residual_correlation_stop(r.correlation_stop)
    .curved_surface_sigma_factor(r.curved_surface_sigma_factor)
    .curved_surface_low_pass(r.curved_surface_low_pass)
    .curved_surface_rerun_at_iteration_limit(r.curved_surface_rerun_at_iteration_limit)
    .rms_bound_along_normals(r.rms_bound_along_normals)
    .near_mean(r.near_mean)
    .white_residual_bound_raise(r.white_residual_bound_raise)
    .correlation_leaves_out_thin_sheets(r.correlation_leaves_out_thin_sheets)
    .curvature_flow_fallback(r.curvature_flow_fallback)
    .thin_sheet_fairing(r.thin_sheet_fairing)
    .volume_restoration(r.volume_restoration)
    .high_noise_guidance(r.high_noise_guidance)
    .tangential_along_features(r.tangential_along_features)
    .callback(r.callback);
}

// Calls `run(CGAL::Sequential_tag())` for one thread, else
// `run(CGAL::Parallel_if_available_tag())` with TBB limited as the request says.
template <typename Run>
PMP::Feature_preserving_smoothing_result with_threads(int threads, const Run& run)
{
  if(threads == 1)
    return run(CGAL::Sequential_tag());
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if(threads > 1)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
#endif
  return run(CGAL::Parallel_if_available_tag());
}

} // namespace

PMP::Feature_preserving_smoothing_result smooth(Mesh& mesh, const Smoothing_request& r)
{
  auto constrained_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:fpsmooth_constrained", false).first;
  auto constrained_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:fpsmooth_constrained", false).first;
  for(std::size_t i = 0; i < r.constrained_vertices.size(); ++i)
    constrained_vertices[Mesh::Vertex_index(Mesh::size_type(i))] = r.constrained_vertices[i];
  if(r.sharp_angle)
    PMP::detect_sharp_edges(mesh, *r.sharp_angle, constrained_edges);
  const auto np =
    named_parameters(r).vertex_is_constrained_map(constrained_vertices).edge_is_constrained_map(constrained_edges);
  const PMP::Feature_preserving_smoothing_result result =
    with_threads(r.threads, [&](auto tag) { return smooth_faces<decltype(tag)>(mesh, r.faces, np); });
  mesh.remove_property_map(constrained_vertices);
  mesh.remove_property_map(constrained_edges);
  return result;
}

PMP::Feature_preserving_smoothing_result smooth(Triangle_input& input, const Smoothing_request& r)
{
  input.is_constrained.assign(input.points.size(), 0);
  for(std::size_t i = 0; i < r.constrained_vertices.size() && i < input.points.size(); ++i)
    input.is_constrained[i] = r.constrained_vertices[i] ? 1 : 0;
  const fps::Smoothing_settings settings = fps::smoothing_settings_of(named_parameters(r));
  return with_threads(r.threads, [&](auto tag) { return fps::smooth_triangles<decltype(tag)>(input, settings); });
}

} // namespace fpsmooth
