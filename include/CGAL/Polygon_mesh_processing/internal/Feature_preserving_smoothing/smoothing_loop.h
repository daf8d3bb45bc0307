// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_SMOOTHING_LOOP_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_SMOOTHING_LOOP_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/filter_pass.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/fold_untangling.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/guided_filter.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/curvature_flow.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/low_pass_filter.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/noise_estimate.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vertex_update.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/volume_restoration.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/working_mesh.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// What the caller asked for; an empty optional is a value the loop chooses from the input.
struct Smoothing_settings
{
  unsigned int iterations = 30;
  Normal_filter filter = Normal_filter::FEATURE_WEIGHTED;
  std::optional<double> sigma;
  unsigned int normal_passes = 1; // filter passes per vertex update (Sun et al. 2007 run several; the paper 1)
  unsigned int vertex_steps = 1;
  double tangential = 0;                    // tangential relaxation per vertex update (0: the paper's update)
  double fold_untangling = 0;               // tangential relaxation at folded faces (0: no fold untangling)
  double vertex_area_exponent = 1;          // the vertex update weighs each face by its area to this power
  std::optional<double> spatial_sigma;      // bilateral filter: centroid-distance sigma
  std::optional<double> range_sigma;        // bilateral filter: normal-difference sigma
  std::optional<double> displacement_bound; // largest distance a vertex may move from its input position
  std::optional<double> rms_displacement_bound; // largest root mean square distance from the input positions
  bool untangling_in_bounds = false;        // the bounds count the fold untangling's moves too
  unsigned int noise_corrections = 0;       // rounds of the residual-noise correction of the automatic bound
  double clean_surface_reading = 1;         // the correction's factor on the result's noise reading
  double correlation_stop = std::numeric_limits<double>::infinity(); // residual correlation that stops the
                                                                     // loop (infinity: none)
  double curved_surface_sigma_factor = 1;  // sigma multiple of the curved-surface rerun (1: no rerun)
  bool curved_surface_low_pass = false;     // the rerun weighs the low-pass filter against its result
  bool curved_surface_rerun_at_iteration_limit = false; // the rerun follows a loop that ran every iteration too
  bool rms_bound_along_normals = false;     // the automatic rms bound measures the moves along the normals
  bool near_mean = false;                   // the feature-weighted filter's feature side is the near mean
  bool white_residual_bound_raise = false;  // the automatic bounds grow once where the estimate read the noise low
  bool correlation_leaves_out_thin_sheets = false; // the residual correlation leaves out faces by thin sheets
  bool curvature_flow_fallback = false;     // a curvature flow where the loops took every move back
  bool thin_sheet_fairing = false;          // the vertices by thin sheets faired from the input where the
                                            // loops moved them beyond the noise
  bool high_noise_guidance = false;         // the near mean gives way to the guidance normals at high noise
  bool volume_restoration = false;          // a closed result gets the input's enclosed volume back
  double tangential_feature_spread = 0;     // > 0: the tangential relaxation along the features
  double tolerance = 0;                     // relative to the mean edge length; 0: run every iteration
  bool want_measures = false;
  std::function<bool(double)> callback; // told the fraction done after each iteration; false stops
};

// The sigmas of the bilateral or guided filter the user left automatic, from the input:
// the mean distance between neighbouring centroids (as Zheng et al. 2011 and Zhang et
// al. 2015) and, for the bilateral filter, a multiple of the median distance to the
// nearest neighbour normal, which measures the noise and not the features (on a clean
// CAD mesh it is nearly 0, so the filter keeps it as it is); for the guided filter,
// whose guidance normals are already smooth, Zhang et al.'s fixed range sigma.
inline void choose_bilateral_sigmas(const Smoothing_settings& settings, const Compressed_rows& neighbors,
                                    const Face_geometry& geometry,
                                    Feature_preserving_smoothing_result& sigmas)
{
  if(!settings.spatial_sigma)
    sigmas.spatial_sigma = mean_neighbor_centroid_distance(neighbors, geometry);
  if(!settings.range_sigma)
    sigmas.range_sigma = settings.filter == Normal_filter::GUIDED
                           ? guided_range_sigma
                           : automatic_range_sigma_factor * median_nearest_normal_distance(neighbors, geometry.normals);
}

// The arrays one iteration works on, allocated in the first iteration and reused by the
// others.
struct Iteration_buffers
{
  Face_geometry geometry;
  std::vector<Vec3> targets, new_positions;
  std::vector<Vec3> input_positions;  // where the vertices were, when their moves are bounded and
                                      // the caller gives no input points
  Guidance_buffers guidance;          // the guided filter's patches and guidance normals
  std::vector<unsigned char> folded;  // per face, whether it is folded (fold untangling)
  std::vector<unsigned char> sheet_faces, sheet_vertices; // spans_a_thin_sheet(), per face and marked
                                                          // on their vertices (thin_sheet_vertices())
  std::vector<Untangling_move> untangling_moves; // per vertex, the sum of its untangling moves, which
                                                 // the bounds leave out (from the first folded face on)

  // Frees what only the iterations use, so that the residual-noise correction after
  // them (its estimate's own arrays) does not raise the peak memory.
  void release_iteration_arrays()
  {
    std::vector<Vec3>().swap(targets);
    std::vector<Vec3>().swap(new_positions);
    std::vector<unsigned char>().swap(folded);
    std::vector<unsigned char>().swap(sheet_faces);
    std::vector<unsigned char>().swap(sheet_vertices);
    guidance = Guidance_buffers{};
  }
};

// The displacement bounds of the call, each the one given or the automatic one from the
// estimated noise level of the input (0 for a clean mesh, which then stays as it is).
// A bound given for single vertices alone replaces the automatic rule: the root mean
// square bound is then none, unless it is given too.
template <typename ConcurrencyTag>
void choose_displacement_bounds(const Smoothing_settings& settings, const Working_arrays& wm,
                                const Compressed_rows& neighbors, const Face_geometry& geometry,
                                Feature_preserving_smoothing_result& outcome)
{
  const double none = std::numeric_limits<double>::infinity();
  if(!settings.displacement_bound)
  {
    const double noise =
      estimate_noise_level<ConcurrencyTag>(wm.triangles, wm.positions, neighbors, wm.vertex_faces, geometry);
    outcome.noise_level = noise > rounding_noise_floor * wm.mean_edge_length ? noise : 0.0;
  }
  outcome.displacement_bound =
    settings.displacement_bound.value_or(automatic_displacement_bound_factor * outcome.noise_level);
  outcome.rms_displacement_bound = settings.rms_displacement_bound.value_or(
    settings.displacement_bound ? none : automatic_rms_displacement_bound_factor * outcome.noise_level);
}

// Where the bounds measure vertex v from: its input position, plus the sum of its fold
// untangling moves when they are left out (`untangling_moves` not empty).
inline Vec3 bound_reference(const Anchors& anchors, const std::vector<Untangling_move>& untangling_moves, std::size_t v)
{
  return untangling_moves.empty() ? anchors[v] : anchors[v] + untangling_moves[v].vec();
}

// The square root of the mean of `squared(v)` over the free vertices (0 when there is
// none). The sum runs in vertex order whatever the threads, so the result does not
// depend on them.
template <typename Squared>
double rms_over_free_vertices(const std::vector<unsigned char>& is_fixed, const Squared& squared)
{
  double sum = 0.0;
  std::size_t free_vertices = 0;
  for(std::size_t v = 0; v < is_fixed.size(); ++v)
    if(!is_fixed[v])
    {
      sum += squared(v);
      ++free_vertices;
    }
  return free_vertices == 0 ? 0.0 : std::sqrt(sum / double(free_vertices));
}

// The root mean square of the free vertices' displacements from their bound_reference()
// along the unit `normals` (one per vertex), the whole displacement of a vertex that
// `on_border` flags (border_vertices()): the measure of Normal_moves.
inline double rms_normal_displacement(const std::vector<Vec3>& positions, const Anchors& anchors,
                                      const std::vector<Untangling_move>& untangling_moves,
                                      const std::vector<Vec3>& normals, const std::vector<unsigned char>& on_border,
                                      const std::vector<unsigned char>& is_fixed)
{
  return rms_over_free_vertices(is_fixed, [&](std::size_t v) {
    const Vec3 move = positions[v] - bound_reference(anchors, untangling_moves, v);
    if(on_border[v])
      return squared_length(move);
    const double d = dot(normals[v], move);
    return d * d;
  });
}

// The root mean square distance of the free vertices from their bound_reference().
inline double rms_displacement(const std::vector<Vec3>& positions, const Anchors& anchors,
                               const std::vector<Untangling_move>& untangling_moves,
                               const std::vector<unsigned char>& is_fixed)
{
  return rms_over_free_vertices(is_fixed, [&](std::size_t v) {
    return squared_length(positions[v] - bound_reference(anchors, untangling_moves, v));
  });
}

// Brings every vertex back towards its bound_reference() by `factor` (0 < factor <= 1)
// of its displacement: the displacements keep their directions and relative sizes.
template <typename ConcurrencyTag>
void scale_displacements(std::vector<Vec3>& positions, const Anchors& anchors,
                         const std::vector<Untangling_move>& untangling_moves, double factor)
{
  parallel_for<ConcurrencyTag>(positions.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      const Vec3 anchor = bound_reference(anchors, untangling_moves, v);
      positions[v] = anchor + factor * (positions[v] - anchor);
    }
  });
}

// Brings every vertex back towards its input position (its anchor) by `factor`
// (0 < factor <= 1), and its untangling sum with it: the distances from
// bound_reference() scale by `factor` too. The residual-noise correction lowers the
// bound below what the loop ran with, and the untangling sums were held within the
// vertex bound of the input's noise: scaled with the displacements, they shrink with the
// noise the result is corrected to.
template <typename ConcurrencyTag>
void scale_displacements_and_untangling_moves(std::vector<Vec3>& positions, const Anchors& anchors,
                                              std::vector<Untangling_move>& untangling_moves, double factor)
{
  parallel_for<ConcurrencyTag>(positions.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      const Vec3 anchor = anchors[v];
      positions[v] = anchor + factor * (positions[v] - anchor);
      if(!untangling_moves.empty())
        untangling_moves[v] = Untangling_move::of(factor * untangling_moves[v].vec());
    }
  });
}

// The residual correlation leaves out the faces by thin sheets only while they are at
// most this share of the faces (residual_correlation()).
constexpr double thin_sheet_most_left_out = 0.5;

// The residual correlation (doc/algorithm.md, "The residual correlation stop"): with r
// the displacement of a vertex from its bound_reference() along a face's normal n,
//
//   rho = sum over faces of (r_a r_b + r_b r_c + r_c r_a) / sum over faces of (r_a^2 + r_b^2 + r_c^2),
//
// the correlation of neighbouring vertices' displacements, in [-1/2, 1]. What the loop
// takes away from noise that is independent from vertex to vertex is white (rho near 0);
// its first iterations take away the roughest part, which alternates between neighbours
// (rho < 0); once they flatten the surface's own curvature, neighbours move together
// (rho > 0). 0 when nothing moved. The sums run in fixed blocks of faces, added in block
// order, so the result does not depend on the threads. With `left_out_vertices`, the
// faces with a corner it marks take no part (thin_sheet_vertices()), unless they are
// more than thin_sheet_most_left_out of all faces: there the sheets are the mesh.
template <typename ConcurrencyTag>
double residual_correlation(const std::vector<Triangle>& triangles, const std::vector<Vec3>& positions,
                            const Anchors& anchors, const std::vector<Untangling_move>& untangling_moves,
                            const std::vector<Vec3>& normals,
                            const std::vector<unsigned char>* left_out_vertices = nullptr)
{
  // the products and squares of every face, of the faces kept, and the faces left out
  const std::array<double, 5> sums = block_sums<ConcurrencyTag, 5>(triangles.size(), [&](std::size_t f) {
    double r[3];
    bool left_out = false;
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t v = triangles[f][k];
      r[k] = dot(positions[v] - bound_reference(anchors, untangling_moves, v), normals[f]);
      left_out = left_out || (left_out_vertices && (*left_out_vertices)[v]);
    }
    const double products = r[0] * r[1] + r[1] * r[2] + r[2] * r[0], squares = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    return std::array<double, 5>{products, squares, left_out ? 0.0 : products, left_out ? 0.0 : squares,
                                 left_out ? 1.0 : 0.0};
  });
  const bool kept_only = left_out_vertices && sums[4] <= thin_sheet_most_left_out * double(triangles.size());
  const double products = kept_only ? sums[2] : sums[0], sum_of_squares = kept_only ? sums[3] : sums[1];
  return sum_of_squares > 0 ? products / sum_of_squares : 0.0;
}

// Thin sheets in the residual correlation (doc/algorithm.md, "Thin sheets in the
// residual correlation"): marks in `marked` (one per vertex of the `number_of_vertices`)
// the corners of the faces `sheet_faces` flags (spans_a_thin_sheet()), so that
// residual_correlation() leaves out every face whose neighbourhood holds such a face.
// False, with nothing marked, when no face is flagged. Sequential: the flagged faces are
// few, and the scan for them is one pass over a byte per face.
inline bool thin_sheet_vertices(const std::vector<Triangle>& triangles, const std::vector<unsigned char>& sheet_faces,
                                std::size_t number_of_vertices, std::vector<unsigned char>& marked)
{
  bool any = false;
  for(std::size_t t = 0; t < triangles.size(); ++t)
  {
    if(!sheet_faces[t])
      continue;
    if(!any)
      marked.assign(number_of_vertices, 0);
    any = true;
    for(Index v : triangles[t])
      marked[v] = 1;
  }
  return any;
}

// Steps 1-4 of section 3, `normal_passes` times: each pass filters the normals the one
// before it left (areas and centroids stay those of the current positions), as Sun et
// al. 2007 iterate their normal filter before each vertex update. Leaves the filtered
// normals in `buffers.targets` and in `measures` (for the feature-weighted filter, when
// not null) the feature measures of the current normals, and in `folded` (when not
// null, for the feature-weighted filter) the fold flags of the current normals
// (flag_folded_faces()) and in `sheets` (when not null, likewise) the thin-sheet flags
// of the current normals (spans_a_thin_sheet()). After more than one pass the normals of
// `buffers.geometry` are those the last pass filtered: the vertex update reads only
// areas, centroids and targets, and the next iteration recomputes the geometry. With the
// guidance normals at high noise (`sigmas.high_noise_guidance` > 0) they are computed
// once from the current normals, before the first pass, and every pass blends with them.
template <typename ConcurrencyTag>
void filter_normals(const Smoothing_settings& settings, const std::vector<Triangle>& triangles,
                    const Compressed_rows& neighbors, const Feature_preserving_smoothing_result& sigmas,
                    Iteration_buffers& buffers, std::vector<double>* measures, std::vector<unsigned char>* folded,
                    std::vector<unsigned char>* sheets = nullptr)
{
  Face_geometry& geometry = buffers.geometry;
  const Feature_side side = settings.near_mean ? Feature_side::NEAR_MEAN : Feature_side::NEAREST_NORMAL;
  const bool guided = sigmas.high_noise_guidance > 0.0; // only with the feature-weighted filter
  if(guided) // every pass blends with the guidance normals of the iteration's current normals
    compute_guidance_normals<ConcurrencyTag>(triangles, neighbors, geometry, buffers.guidance);
  auto pass = [&](std::vector<double>* pass_measures, std::vector<unsigned char>* pass_folded,
                  std::vector<unsigned char>* pass_sheets) {
    if(settings.filter == Normal_filter::GUIDED)
      guided_filter_pass<ConcurrencyTag>(triangles, neighbors, geometry, sigmas.spatial_sigma, sigmas.range_sigma,
                                         buffers.guidance, buffers.targets);
    else
      filter_face_normals_pass<ConcurrencyTag>(
        settings.filter, neighbors, geometry, sigmas, side, pass_measures, pass_folded, buffers.targets, pass_sheets,
        guided ? Guidance_blend{&buffers.guidance.guidance, sigmas.high_noise_guidance} : Guidance_blend{});
  };
  pass(measures, folded, sheets);
  for(unsigned int p = 1; p < settings.normal_passes; ++p)
  {
    geometry.normals.swap(buffers.targets);
    pass(nullptr, nullptr, nullptr);
  }
}

// The white-residual bound raise (doc/algorithm.md, "The white-residual bound raise"):
// both automatic bounds grow by this factor, once, where the root mean square bound
// stops a loop whose residual is still white and whose result reads little of the
// input's estimate.
constexpr double white_residual_bound_raise_factor = 1.5;

// The residual correlation of the iteration before must lie above this: the first
// iterations take away the roughest part of the noise, which alternates between
// neighbours (-0.27 to -0.19 after one iteration on every mesh measured), and say
// nothing yet of the noise left.
constexpr double white_residual_least_correlation = -0.1;

// The noise level read on the positions where the bound stops the loop must be less
// than this fraction of the input's: what the input's estimate read was taken away,
// so it was noise (a clean curved mesh keeps most of its reading: CGAL's bear 0.59).
constexpr double white_residual_most_reading = 0.25;

// Whether the root mean square bound, reached after iteration `it`, stopped a loop while
// the input's estimate read the noise low, as it does under noise in random directions
// (the median of residuals whose tail is heavier than a Gaussian's): what the loop takes
// away is still white (`correlation`, the residual correlation of the iteration before,
// between white_residual_least_correlation and the stop), and the positions read less
// than white_residual_most_reading of the input's estimate. Recomputes `geometry` on the
// positions (the next iteration computes it anyway).
template <typename ConcurrencyTag>
bool estimate_read_the_noise_low(unsigned int it, double correlation, double correlation_stop, const Working_arrays& wm,
                                 const Compressed_rows& neighbors, double noise_level, Face_geometry& geometry)
{
  if(it == 0 || !(correlation > white_residual_least_correlation && correlation < correlation_stop))
    return false;
  compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
  return estimate_noise_level<ConcurrencyTag>(wm.triangles, wm.positions, neighbors, wm.vertex_faces, geometry) <
         white_residual_most_reading * noise_level;
}

// The residual-noise correction of the automatic root mean square bound (doc/algorithm.md,
// "The residual-noise correction"). The input's estimate e0 also reads what the
// estimator reads on the clean surface (the curvature of a coarse mesh); on the result,
// whose noise is gone, the estimate e1 reads only that. The two add in quadrature, so the
// noise is sqrt(e0^2 - e1^2): the bound becomes the factor times that, and the result's
// displacements from `anchors` are scaled onto it when farther (measured along the
// vertex normals of the result when `along_normals`, a border vertex's whole move, as the
// loop then measures them).
// The loop flattens the clean surface too, so the result reads less of it than the clean
// surface would: the clean surface's reading is taken as `reading_factor` x e1. `rounds`
// times, each reading the result the one before left. Records e1 of the last round and
// the bound. The factor on the noise is the raised one where the loop raised its bounds.
template <typename ConcurrencyTag>
void correct_for_residual_noise(unsigned int rounds, double reading_factor, bool along_normals, Working_arrays& wm,
                                const Compressed_rows& neighbors, const std::vector<unsigned char>& on_border,
                                const Anchors& anchors, Iteration_buffers& buffers,
                                Feature_preserving_smoothing_result& outcome)
{
  const double e0 = outcome.noise_level;
  const double factor =
    automatic_rms_displacement_bound_factor * (outcome.bounds_raised ? white_residual_bound_raise_factor : 1.0);
  for(unsigned int round = 0; round < rounds; ++round)
  {
    compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, buffers.geometry, false);
    const double e1 =
      estimate_noise_level<ConcurrencyTag>(wm.triangles, wm.positions, neighbors, wm.vertex_faces, buffers.geometry);
    outcome.residual_noise_level = e1;
    const double surface_reading = reading_factor * e1;
    outcome.rms_displacement_bound = (std::min)(
      outcome.rms_displacement_bound,
      factor * std::sqrt((std::max)(0.0, e0 * e0 - surface_reading * surface_reading)));
    const double rms =
      along_normals ? rms_normal_displacement(wm.positions, anchors, buffers.untangling_moves,
                                              vertex_normals<ConcurrencyTag>(wm.triangles, wm.vertex_faces, wm.positions),
                                              on_border, wm.is_fixed)
                    : rms_displacement(wm.positions, anchors, buffers.untangling_moves, wm.is_fixed);
    if(!(rms > outcome.rms_displacement_bound))
      break;
    scale_displacements_and_untangling_moves<ConcurrencyTag>(wm.positions, anchors, buffers.untangling_moves,
                                                             outcome.rms_displacement_bound / rms);
  }
}

// How a loop of run_smoothing_once() ended.
enum class Loop_end
{
  NOTHING_MOVED,    // no iteration ran: a bound of 0, or none asked for
  RMS_BOUND,        // the vertices moved as far from the input as the noise explains
  CORRELATION_STOP, // what the loop took away was white noise no more
  EVERY_ITERATION,  // the iterations ran out before either
  EARLY_STOP        // the tolerance or the callback
};

// Whether a loop that ended so stopped short of the noise the input holds, at a sigma the
// curved-surface rerun may raise (doc/algorithm.md, "The curved-surface rerun"): the
// correlation stop, or, with `at_iteration_limit`, every iteration without the root mean
// square bound ("Loops that run every iteration").
inline bool stopped_short_of_the_noise(Loop_end end, bool at_iteration_limit)
{
  return end == Loop_end::CORRELATION_STOP || (at_iteration_limit && end == Loop_end::EVERY_ITERATION);
}

// Guidance normals at high noise (doc/algorithm.md, "Guidance normals at high noise"): the
// guidance normals' share of the feature side grows from 0 at the first of these estimated
// noise levels to 1 at the second, in mean edge lengths.
constexpr double high_noise_guidance_first_noise_level = 0.3;
constexpr double high_noise_guidance_full_noise_level = 0.31;

// The share of the faces' guidance normals in the feature side of a loop with the near
// mean: with `high_noise_guidance`, 0 up to high_noise_guidance_first_noise_level mean edge
// lengths of noise estimated from the input (`outcome`), 1 from
// high_noise_guidance_full_noise_level on, linear between. At such levels the noise tilts a
// face by 30 degrees or more, and the nearest third of its neighbours' normals is mostly
// noise too.
inline double high_noise_guidance_share(const Smoothing_settings& settings, const Working_arrays& wm,
                                        const Feature_preserving_smoothing_result& outcome)
{
  if(!(settings.high_noise_guidance && settings.near_mean && settings.filter == Normal_filter::FEATURE_WEIGHTED &&
       wm.mean_edge_length > 0.0))
    return 0.0;
  const double level = outcome.noise_level / wm.mean_edge_length;
  return std::clamp((level - high_noise_guidance_first_noise_level) /
                      (high_noise_guidance_full_noise_level - high_noise_guidance_first_noise_level),
                    0.0, 1.0);
}

// The iteration of section 3: filter the face normals (steps 1-4), fit the vertices
// to them (step 5, `vertex_steps` Jacobi steps with the same targets), until
// `iterations` passes ran or the largest move fell below the tolerance (step 6).
// The automatic sigma is chosen once, from the feature measures of the input. A
// callback that returns false stops the loop after a complete iteration. The bounds
// measure the moves from `given_anchors` (the input positions) when not null, else
// from a copy of the positions the loop takes. `on_border` (border_vertices()) is read
// with the automatic bounds only. `end` tells how the loop ended.
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result run_smoothing_once(Working_arrays& wm, const Compressed_rows& neighbors,
                                                       const std::vector<unsigned char>& on_border,
                                                       const Smoothing_settings& settings, std::vector<double>& measures,
                                                       const Anchors* given_anchors, Loop_end& end)
{
  end = settings.iterations > 0 ? Loop_end::EVERY_ITERATION : Loop_end::NOTHING_MOVED;
  Feature_preserving_smoothing_result outcome;
  outcome.sigma = settings.sigma.value_or(0.0);
  outcome.spatial_sigma = settings.spatial_sigma.value_or(0.0);
  outcome.range_sigma = settings.range_sigma.value_or(0.0);
  const bool feature_weighted = settings.filter == Normal_filter::FEATURE_WEIGHTED;
  // the vertex update computes the centroids it reads; only these filters read them too
  const bool filter_reads_centroids =
    settings.filter == Normal_filter::BILATERAL || settings.filter == Normal_filter::GUIDED;
  const double move_tolerance = settings.tolerance * wm.mean_edge_length;
  const bool automatic_bound = !settings.displacement_bound && !settings.rms_displacement_bound;
  bool correlation_stop = false; // with the automatic bounds on a noisy input (known after the first estimate)

  Iteration_buffers buffers;
  Anchors anchors; // none until a bound is known
  Displacement_limit limit; // none until the bound is known
  Face_geometry& geometry = buffers.geometry;
  for(unsigned int it = 0; it < settings.iterations; ++it)
  {
    compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, filter_reads_centroids);
    if(it == 0)
    {
      choose_displacement_bounds<ConcurrencyTag>(settings, wm, neighbors, geometry, outcome);
      outcome.high_noise_guidance = high_noise_guidance_share(settings, wm, outcome);
      if(!(outcome.displacement_bound > 0.0 && outcome.rms_displacement_bound > 0.0)) // nothing may move
      {
        end = Loop_end::NOTHING_MOVED;
        if(settings.want_measures)
          compute_feature_measures<ConcurrencyTag>(neighbors, geometry.normals, measures);
        break;
      }
      if(given_anchors)
        anchors = *given_anchors;
      else if(std::isfinite(outcome.displacement_bound) || std::isfinite(outcome.rms_displacement_bound))
      {
        buffers.input_positions = wm.positions;
        anchors = Anchors{buffers.input_positions.data(), Vec3{}};
      }
      if(std::isfinite(outcome.displacement_bound))
        limit = Displacement_limit{anchors, outcome.displacement_bound};
      correlation_stop = automatic_bound && std::isfinite(settings.correlation_stop);
    }
    // the feature-weighted pass computes the measures itself; they are needed before it
    // only to choose sigma, once, and for other filters only when the caller wants them
    const bool choose_sigma = it == 0 && !settings.sigma && feature_weighted;
    if(choose_sigma || (settings.want_measures && !feature_weighted))
      compute_feature_measures<ConcurrencyTag>(neighbors, geometry.normals, measures);
    if(choose_sigma)
      outcome.sigma = automatic_sigma(measures, geometry.normals);
    if(!settings.want_measures) // only the caller reads them after the sigma
      std::vector<double>().swap(measures);
    if(it == 0 && (settings.filter == Normal_filter::BILATERAL || settings.filter == Normal_filter::GUIDED))
      choose_bilateral_sigmas(settings, neighbors, geometry, outcome);
    // the feature-weighted pass flags the folded faces as it walks the neighbourhoods;
    // for the other filters flag_folded_faces() walks them once more
    const bool untangle = settings.fold_untangling > 0.0;
    if(untangle && !feature_weighted)
      flag_folded_faces<ConcurrencyTag>(neighbors, geometry, buffers.folded);
    // the residual correlation leaves out the faces by thin sheets, which the
    // feature-weighted pass flags as it walks the neighbourhoods
    const bool leave_out_sheets = correlation_stop && feature_weighted && settings.correlation_leaves_out_thin_sheets;
    filter_normals<ConcurrencyTag>(settings, wm.triangles, neighbors, outcome, buffers,
                                   settings.want_measures ? &measures : nullptr,
                                   untangle && feature_weighted ? &buffers.folded : nullptr,
                                   leave_out_sheets ? &buffers.sheet_faces : nullptr);
    if(untangle && it == 0)
      outcome.folded_faces = count_folded_faces(buffers.folded);
    if(untangle)
      give_folded_faces_their_neighbors_target<ConcurrencyTag>(neighbors, geometry, buffers.folded, buffers.targets);
    if(untangle && limit.anchors.points && !settings.untangling_in_bounds && !limit.untangling_moves &&
       std::find(buffers.folded.begin(), buffers.folded.end(), 1) != buffers.folded.end())
    { // the bounds leave the untangling's moves out from the first folded face on
      buffers.untangling_moves.assign(wm.positions.size(), Untangling_move{});
      limit.untangling_moves = &buffers.untangling_moves;
    }
    const Vertex_update_weights weights{settings.tangential, settings.fold_untangling,
                                        untangle ? &buffers.folded : nullptr, settings.tangential_feature_spread,
                                        settings.vertex_area_exponent};
    // the automatic bound is the noise estimate's, which reads along the normals: with
    // rms_bound_along_normals the moves are measured along the vertices' fitted normals,
    // a border vertex's whole (its tangential move changes the shape)
    const bool along_normals = settings.rms_bound_along_normals && automatic_bound && limit.anchors.points &&
                               std::isfinite(outcome.rms_displacement_bound);
    Normal_moves normal_moves{&on_border};
    double largest_move = 0;
    for(unsigned int step = 0; step < settings.vertex_steps; ++step)
    {
      if(step > 0)
        compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
      largest_move = fit_vertices_to_targets<ConcurrencyTag>(wm.triangles, wm.positions, wm.is_fixed, wm.vertex_faces,
                                                             geometry, buffers.targets, buffers.new_positions, weights,
                                                             limit, along_normals ? &normal_moves : nullptr);
      wm.positions.swap(buffers.new_positions);
    }
    outcome.iterations = it + 1;
    if(std::isfinite(outcome.rms_displacement_bound))
    {
      const double rms = along_normals
                           ? normal_moves.rms()
                           : rms_displacement(wm.positions, anchors, buffers.untangling_moves, wm.is_fixed);
      if(rms > outcome.rms_displacement_bound && settings.white_residual_bound_raise && correlation_stop &&
         !outcome.bounds_raised &&
         estimate_read_the_noise_low<ConcurrencyTag>(it, outcome.residual_correlation, settings.correlation_stop, wm,
                                                     neighbors, outcome.noise_level, geometry))
      {
        outcome.bounds_raised = true;
        outcome.rms_displacement_bound *= white_residual_bound_raise_factor;
        outcome.displacement_bound *= white_residual_bound_raise_factor;
        limit.bound = outcome.displacement_bound;
      }
      if(rms > outcome.rms_displacement_bound)
      {
        const double factor = outcome.rms_displacement_bound / rms;
        scale_displacements<ConcurrencyTag>(wm.positions, anchors, buffers.untangling_moves, factor);
        end = Loop_end::RMS_BOUND;
        break;
      }
    }
    if(correlation_stop)
    {
      const bool by_sheets = leave_out_sheets && thin_sheet_vertices(wm.triangles, buffers.sheet_faces,
                                                                     wm.positions.size(), buffers.sheet_vertices);
      outcome.residual_correlation = residual_correlation<ConcurrencyTag>(
        wm.triangles, wm.positions, anchors, buffers.untangling_moves, buffers.targets,
        by_sheets ? &buffers.sheet_vertices : nullptr);
      if(outcome.residual_correlation >= settings.correlation_stop)
      {
        end = Loop_end::CORRELATION_STOP;
        break;
      }
    }
    if((largest_move <= move_tolerance && settings.tolerance > 0) ||
       (settings.callback && !settings.callback(double(it + 1) / settings.iterations)))
    {
      end = Loop_end::EARLY_STOP;
      break;
    }
  }
  buffers.release_iteration_arrays();
  if(automatic_bound && outcome.iterations > 0 && outcome.noise_level > 0.0)
    correct_for_residual_noise<ConcurrencyTag>(settings.noise_corrections, settings.clean_surface_reading,
                                               settings.rms_bound_along_normals, wm, neighbors, on_border, anchors,
                                               buffers, outcome);
  return outcome;
}

// The curved-surface rerun takes a result whose feature tail ratio lies between these
// for a smoothly curved surface (doc/algorithm.md, "The curved-surface rerun"): above
// the greatest, the faces along crisp creases hold the tail; below the least, the
// measure is nearly as large on every face as on the creases (a mesh too coarse for its
// creases, each face's neighbourhood spanning one).
constexpr double curved_surface_least_tail_ratio = 3.0;
constexpr double curved_surface_greatest_tail_ratio = 12.0;

// Nor does it take a result whose feature tail rises more steeply than this from its
// 90th to its 95th percentile: flat patches meeting at a few sharp edges, whose faces are
// fewer than a tenth of all and hold the tail above the 95th percentile, orders of
// magnitude above the flat faces (the square torus: 900 to 1 800; organic models up to
// 2.8, the turbine's curved blades, which gain from the rerun, up to 14).
constexpr double curved_surface_greatest_tail_rise = 100.0;

// Whether a result's feature tail reads a smoothly curved surface (the curved-surface rerun).
inline bool reads_a_smoothly_curved_surface(const Feature_tail& tail)
{
  return tail.ratio > curved_surface_least_tail_ratio && tail.ratio < curved_surface_greatest_tail_ratio &&
         tail.rise <= curved_surface_greatest_tail_rise;
}

// Where the feature tail rises above curved_surface_greatest_tail_rise (flat patches
// meeting at a few sharp edges) the call runs again with this many vertex-update steps
// per iteration (doc/algorithm.md, "Flat bands: more vertex steps"): the centroid planes
// of eqs. 4-5 bias no vertex of a flat patch, and one step per iteration leaves them
// short of the noise.
constexpr unsigned int flat_patch_vertex_steps = 3;

// The feature tail of the mesh at its current positions (sampled_feature_tail()).
template <typename ConcurrencyTag>
Feature_tail feature_tail_of(const Working_arrays& wm, const Compressed_rows& neighbors)
{
  Face_geometry geometry;
  compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
  return sampled_feature_tail<ConcurrencyTag>(neighbors, geometry.normals);
}

// The noise level estimated on the mesh at its current positions (estimate_noise_level()).
template <typename ConcurrencyTag>
double noise_level_of(const Working_arrays& wm, const Compressed_rows& neighbors)
{
  Face_geometry geometry;
  compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
  return estimate_noise_level<ConcurrencyTag>(wm.triangles, wm.positions, neighbors, wm.vertex_faces, geometry);
}

// The low-pass candidate of the curved-surface rerun (doc/algorithm.md, "The low-pass
// candidate"): its probe moves each input vertex by this multiple of the estimated noise
// level along its normal, a small change that the loop's stops and bounds follow.
constexpr double low_pass_probe_scale = 0.1;
// The low-pass filter runs up to this many steps, and stops once neither of its scores
// has improved for `low_pass_patience` of them (least_risk_low_pass()).
constexpr unsigned int low_pass_max_steps = 200;
constexpr unsigned int low_pass_patience = 10;

// The curved-surface rerun's result (in `wm.positions`, with its `outcome`) against the
// low-pass filter from the input (`anchors`), both scored by gcv_score() along the
// vertex normals of the rerun's result with the same probe: for the rerun, its response
// is a second run of it (`rerun` settings, no callback) from the input moved by
// `low_pass_probe_scale` x the noise level along the probe field; for the low-pass
// filter, its least score. Where the filter scores lower, its steps are those of least
// normal-error risk (least_risk_low_pass()): the risk's finite-difference trace of a
// nonlinear rerun is not reliable enough to weigh the two (doc/algorithm.md, "The
// low-pass candidate"). The low-pass result is held within the rerun's root mean square
// bound along the normals.
template <typename ConcurrencyTag>
void weigh_low_pass_against_rerun(Working_arrays& wm, const Compressed_rows& neighbors,
                                  const std::vector<unsigned char>& on_border, const Smoothing_settings& rerun,
                                  const Anchors& anchors, Feature_preserving_smoothing_result& outcome)
{
  const std::size_t n = wm.positions.size();
  const double scale = low_pass_probe_scale * outcome.noise_level;
  if(!(scale > 0.0) || !outcome.moved_vertices())
    return;
  const std::vector<Vec3> input = anchors.positions(n);
  const std::vector<Vec3> result = wm.positions;
  const std::vector<Vec3> normals = vertex_normals<ConcurrencyTag>(wm.triangles, wm.vertex_faces, result);
  Smoothing_residuals rerun_residuals;
  {
    std::vector<Vec3> probed = probe_field(normals);
    for(std::size_t v = 0; v < n; ++v)
      probed[v] = input[v] + scale * probed[v];
    wm.positions = probed;
    Smoothing_settings probe_run = rerun;
    probe_run.callback = nullptr;
    probe_run.want_measures = false;
    std::vector<double> no_measures;
    Loop_end end;
    const Anchors probed_anchors{probed.data(), Vec3{}};
    run_smoothing_once<ConcurrencyTag>(wm, neighbors, on_border, probe_run, no_measures, &probed_anchors, end);
    std::vector<Vec3>& response = probed; // the probed input is read no more
    for(std::size_t v = 0; v < n; ++v)
      response[v] = (1.0 / scale) * (wm.positions[v] - result[v]);
    rerun_residuals = smoothing_residuals<ConcurrencyTag>(wm.triangles, input, result, response, normals);
  }
  const Umbrella_rings rings = umbrella_rings<ConcurrencyTag>(wm.triangles, wm.vertex_faces, wm.is_fixed);
  const double rerun_gcv = gcv_score(rerun_residuals);
  const Low_pass_choice low_pass = least_risk_low_pass<ConcurrencyTag>(wm.triangles, rings, input, normals,
                                                                       low_pass_max_steps, low_pass_patience, rerun_gcv);
  if(!(low_pass.least_gcv < rerun_gcv))
  {
    wm.positions = result;
    return;
  }
  wm.positions = low_pass_filtered<ConcurrencyTag>(rings, input, low_pass.steps);
  outcome.low_pass_steps = low_pass.steps;
  const double rms = rms_normal_displacement(wm.positions, anchors, {}, normals, on_border, wm.is_fixed);
  if(rms > outcome.rms_displacement_bound)
    scale_displacements<ConcurrencyTag>(wm.positions, anchors, {}, outcome.rms_displacement_bound / rms);
}

// Whether the call may run the loop again from the input: with the feature-weighted filter,
// the automatic sigma and bounds, and the residual correlation stop, which ends the loops
// such a rerun follows.
inline bool may_run_again(const Smoothing_settings& settings)
{
  return settings.filter == Normal_filter::FEATURE_WEIGHTED && !settings.sigma && !settings.displacement_bound &&
         !settings.rms_displacement_bound && std::isfinite(settings.correlation_stop);
}

// Whether the call may run the curved-surface rerun (below).
inline bool may_rerun_curved_surface(const Smoothing_settings& settings)
{
  const double factor = settings.curved_surface_sigma_factor;
  return may_run_again(settings) && std::isfinite(factor) && factor > 0.0 && factor != 1.0;
}

// The loop run again from the input positions (`anchors`) with `rerun`, the result of
// the first run read as `tail` (the curved-surface and flat-patch reruns).
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result
rerun_from_the_input(Working_arrays& wm, const Compressed_rows& neighbors, const std::vector<unsigned char>& on_border,
                     const Smoothing_settings& rerun, std::vector<double>& measures, const Anchors* anchors,
                     const Feature_tail& tail)
{
  wm.positions = anchors->positions(wm.positions.size());
  Loop_end end;
  Feature_preserving_smoothing_result outcome =
    run_smoothing_once<ConcurrencyTag>(wm, neighbors, on_border, rerun, measures, anchors, end);
  outcome.feature_tail_ratio = tail.ratio;
  outcome.feature_tail_rise = tail.rise;
  return outcome;
}

// The curved-surface rerun (doc/algorithm.md, "The curved-surface rerun") of a loop
// run with `settings` that stopped short of the noise (stopped_short_of_the_noise()),
// its result in `wm.positions`, its `outcome` given: a result whose feature tail reads a
// smoothly curved surface (reads_a_smoothly_curved_surface()) is taken back and the loop
// runs again from the input positions (`anchors`) with `curved_surface_sigma_factor`
// times that sigma; its result, weighed against the low-pass candidate, is the call's.
// A result whose tail rises above curved_surface_greatest_tail_rise gets the flat-patch
// rerun instead: the loop runs again from the input with flat_patch_vertex_steps
// vertex-update steps per iteration (unless it had as many). Any other is kept.
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result
rerun_curved_surface(Working_arrays& wm, const Compressed_rows& neighbors, const std::vector<unsigned char>& on_border,
                     const Smoothing_settings& settings, std::vector<double>& measures, const Anchors* anchors,
                     Feature_preserving_smoothing_result outcome)
{
  const Feature_tail tail = feature_tail_of<ConcurrencyTag>(wm, neighbors);
  outcome.feature_tail_ratio = tail.ratio;
  outcome.feature_tail_rise = tail.rise;
  Smoothing_settings rerun = settings;
  if(tail.rise > curved_surface_greatest_tail_rise && settings.vertex_steps < flat_patch_vertex_steps)
  { // the flat-patch rerun (doc/algorithm.md, "Flat bands: more vertex steps")
    rerun.vertex_steps = flat_patch_vertex_steps;
    outcome = rerun_from_the_input<ConcurrencyTag>(wm, neighbors, on_border, rerun, measures, anchors, tail);
    outcome.flat_patch_rerun = true;
    return outcome;
  }
  if(!(reads_a_smoothly_curved_surface(tail) && outcome.sigma > 0.0))
    return outcome;
  rerun.sigma = settings.curved_surface_sigma_factor * outcome.sigma;
  outcome = rerun_from_the_input<ConcurrencyTag>(wm, neighbors, on_border, rerun, measures, anchors, tail);
  outcome.curved_surface_rerun = true;
  if(settings.curved_surface_low_pass)
    weigh_low_pass_against_rerun<ConcurrencyTag>(wm, neighbors, on_border, rerun, *anchors, outcome);
  return outcome;
}

// run_smoothing_once(), and where the feature-weighted filter ran with the automatic
// sigma and bounds and stopped short of the noise, the curved-surface rerun
// (rerun_curved_surface(); `anchors`, the input positions, are needed then).
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result
run_with_curved_surface_rerun(Working_arrays& wm, const Compressed_rows& neighbors,
                              const std::vector<unsigned char>& on_border, const Smoothing_settings& settings,
                              std::vector<double>& measures, const Anchors* anchors)
{
  Loop_end end;
  const Feature_preserving_smoothing_result outcome =
    run_smoothing_once<ConcurrencyTag>(wm, neighbors, on_border, settings, measures, anchors, end);
  if(!(may_rerun_curved_surface(settings) && stopped_short_of_the_noise(end, settings.curved_surface_rerun_at_iteration_limit)))
    return outcome;
  return rerun_curved_surface<ConcurrencyTag>(wm, neighbors, on_border, settings, measures, anchors, outcome);
}

// The near mean's loop and what follows it (doc/algorithm.md, "The near mean"): where the
// call may run again (may_run_again()) with the near mean, its loop runs first. Where the
// residual correlation stop ended it, the call runs again from the input (`anchors`)
// with eq. 9's nearest normal, its curved-surface rerun as before; where every iteration
// ran (with `curved_surface_rerun_at_iteration_limit`), the near mean's result gets the
// curved-surface rerun; else it is the call's. Without the near mean,
// run_with_curved_surface_rerun().
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result run_near_mean_first(Working_arrays& wm, const Compressed_rows& neighbors,
                                                        const std::vector<unsigned char>& on_border,
                                                        const Smoothing_settings& settings,
                                                        std::vector<double>& measures, const Anchors* anchors)
{
  if(!(may_run_again(settings) && settings.near_mean))
    return run_with_curved_surface_rerun<ConcurrencyTag>(wm, neighbors, on_border, settings, measures, anchors);
  const bool may_rerun = may_rerun_curved_surface(settings);
  Loop_end end;
  const Feature_preserving_smoothing_result near_mean_outcome =
    run_smoothing_once<ConcurrencyTag>(wm, neighbors, on_border, settings, measures, anchors, end);
  if(end != Loop_end::CORRELATION_STOP)
    return may_rerun && stopped_short_of_the_noise(end, settings.curved_surface_rerun_at_iteration_limit)
             ? rerun_curved_surface<ConcurrencyTag>(wm, neighbors, on_border, settings, measures, anchors,
                                                    near_mean_outcome)
             : near_mean_outcome;
  wm.positions = anchors->positions(wm.positions.size());
  Smoothing_settings nearest_normal = settings;
  nearest_normal.near_mean = false;
  Feature_preserving_smoothing_result outcome =
    run_with_curved_surface_rerun<ConcurrencyTag>(wm, neighbors, on_border, nearest_normal, measures, anchors);
  outcome.nearest_normal_rerun = true;
  return outcome;
}

// The curvature-flow fallback (doc/algorithm.md, "The curvature-flow fallback"): its
// first step is curvature_flow_first_step times the squared mean edge length long, each
// next one curvature_flow_step_growth times longer, at most curvature_flow_most_steps.
constexpr double curvature_flow_first_step = 1e-3;
constexpr double curvature_flow_step_growth = 1.5;
constexpr unsigned int curvature_flow_most_steps = 40;
// What the first step takes away is noise only when it is white: above this residual
// correlation it is the surface's own curvature (clean curved meshes read 0.5 to 0.9).
constexpr double curvature_flow_most_first_correlation = 0.1;
// The flow stops where what it took away turns from noise to shape: where its residual
// correlation reaches this (neighbouring vertices moving together), or where its root
// mean square move reaches this many times the estimated noise level, which on coarse
// meshes of thin triangles barely follows the noise (doc/algorithm.md, "The
// curvature-flow fallback").
constexpr double curvature_flow_stop_correlation = 0.3;
constexpr double curvature_flow_most_rms_move = 2.0;
// The fallback runs only where the estimated noise level is at least this fraction of the
// mean edge length: below it noise tilts a face by about a degree at most, and the estimate
// reads mostly the clean surface's own variation (clean bunny00 0.008).
constexpr double curvature_flow_least_noise_level = 0.01;

// The vertices a flow holds (curvature_flow_step()): the fixed and border ones, and those
// `moving` does not mark (when given).
inline std::vector<unsigned char> flow_held_vertices(const Working_arrays& wm, const std::vector<unsigned char>& on_border,
                                                     const std::vector<unsigned char>* moving = nullptr)
{
  std::vector<unsigned char> held(wm.positions.size());
  for(std::size_t v = 0; v < held.size(); ++v)
    held[v] = wm.is_fixed[v] || on_border[v] || (moving && !(*moving)[v]);
  return held;
}

// The root mean square move from the input (`anchors`) of the vertices `skipped` does not
// mark, at `positions`: along the vertex normals with `along_normals` (a border vertex's
// whole move), as the loop's bound measures it, else as distances. The measure of the
// curvature-flow fallback and the thin-sheet fairing.
template <typename ConcurrencyTag>
double rms_flow_move(const Working_arrays& wm, const std::vector<Vec3>& positions, const Anchors& anchors,
                     const std::vector<unsigned char>& on_border, const std::vector<unsigned char>& skipped,
                     bool along_normals)
{
  return along_normals ? rms_normal_displacement(positions, anchors, {},
                                                 vertex_normals<ConcurrencyTag>(wm.triangles, wm.vertex_faces, positions),
                                                 on_border, skipped)
                       : rms_displacement(positions, anchors, {}, skipped);
}

// The schedule of the curvature-flow fallback and the thin-sheet fairing: lengths dt from
// curvature_flow_first_step times the squared mean edge length, each
// curvature_flow_step_growth times the one before, at most curvature_flow_most_steps;
// `step(dt, current, next)` makes the next positions from the current ones (false: it
// failed or refused, and the flow ends where it is). The first whose `displacement` (a
// move from the input, or a share of the fallback's limits) reaches `target` ends the
// flow, `current` going back between the last two to where the displacement equals it.
// Returns the steps taken (0: `current` as it was).
template <typename Step, typename Displacement>
unsigned int flow_to_the_noise(double mean_edge_length, double target, std::vector<Vec3>& current, const Step& step,
                               const Displacement& displacement)
{
  std::vector<Vec3> next;
  double moved = 0.0, dt = curvature_flow_first_step * mean_edge_length * mean_edge_length;
  unsigned int steps = 0;
  for(; steps < curvature_flow_most_steps; ++steps, dt *= curvature_flow_step_growth)
  {
    if(!step(dt, current, next))
      break;
    const double next_moved = displacement(next);
    if(next_moved >= target)
    {
      const double share = next_moved > moved ? (target - moved) / (next_moved - moved) : 1.0;
      for(std::size_t v = 0; v < current.size(); ++v)
        current[v] += share * (next[v] - current[v]);
      return steps + 1;
    }
    current.swap(next);
    moved = next_moved;
  }
  return steps;
}

// The curvature-flow fallback, from the input positions (`anchors`) of a call that
// estimated their noise level above 0 (`outcome`): the implicit mean curvature flow
// (curvature_flow_step()), the border and fixed vertices held, stops at the first step
// whose residual correlation (residual_correlation() against the faces' normals) reaches
// curvature_flow_stop_correlation, or whose root mean square displacement (along the
// vertex normals with `along_normals`, as the loop's bound) reaches
// curvature_flow_most_rms_move times the noise level, whichever comes first, and the
// positions go back along that step to where the first of the two reaches its limit; a
// vertex farther from its input position than the displacement bound is brought back onto
// it. The positions are left as they are (and no step counted) when the first step's
// residual correlation is above curvature_flow_most_first_correlation. Records the steps
// taken in the outcome.
template <typename ConcurrencyTag>
void run_curvature_flow_fallback(Working_arrays& wm, const std::vector<unsigned char>& on_border,
                                 const Anchors& anchors, bool along_normals, Feature_preserving_smoothing_result& outcome)
{
  const std::size_t n = wm.positions.size();
  const std::vector<unsigned char> held = flow_held_vertices(wm, on_border);
  const auto correlation = [&](const std::vector<Vec3>& positions) {
    Face_geometry geometry;
    compute_face_geometry<ConcurrencyTag>(wm.triangles, positions, geometry, false);
    return residual_correlation<ConcurrencyTag>(wm.triangles, positions, anchors, {}, geometry.normals);
  };
  // each limit as a share of itself: the flow stops where the larger share reaches 1
  const auto reached = [&](const std::vector<Vec3>& positions) {
    const double moved = rms_flow_move<ConcurrencyTag>(wm, positions, anchors, on_border, wm.is_fixed, along_normals);
    return (std::max)(moved / (curvature_flow_most_rms_move * outcome.noise_level),
                      correlation(positions) / curvature_flow_stop_correlation);
  };
  std::vector<Vec3> current = anchors.positions(n);
  bool first = true;
  const auto step = [&](double dt, const std::vector<Vec3>& from, std::vector<Vec3>& next) {
    if(!curvature_flow_step(wm.triangles, wm.vertex_faces, from, held, dt, next))
      return false;
    return !std::exchange(first, false) || correlation(next) <= curvature_flow_most_first_correlation;
  };
  const unsigned int steps = flow_to_the_noise(wm.mean_edge_length, 1.0, current, step, reached);
  if(steps == 0)
    return;
  for(std::size_t v = 0; v < n; ++v)
    current[v] = within_bound(current[v], anchors[v], outcome.displacement_bound);
  wm.positions = std::move(current);
  outcome.curvature_flow_steps = steps;
}

// Whether the call takes the curvature-flow fallback (run_smoothing()) for the loops'
// result in `wm.positions`, their `outcome` given: on an input whose noise level it
// estimated at curvature_flow_least_noise_level mean edge lengths or more, where the loops
// took every move back or their result's feature tail ratio is below
// curved_surface_least_tail_ratio while it still reads white_residual_most_reading of
// the input's noise level or more. Records the tail read in the outcome when it takes it.
template <typename ConcurrencyTag>
bool takes_the_curvature_flow_fallback(const Working_arrays& wm, const Compressed_rows& neighbors,
                                       Feature_preserving_smoothing_result& outcome)
{
  if(!(outcome.noise_level >= curvature_flow_least_noise_level * wm.mean_edge_length && outcome.noise_level > 0.0))
    return false;
  if(!outcome.moved_vertices())
    return true;
  const Feature_tail tail = feature_tail_of<ConcurrencyTag>(wm, neighbors);
  if(!(tail.ratio < curved_surface_least_tail_ratio) ||
     noise_level_of<ConcurrencyTag>(wm, neighbors) < white_residual_most_reading * outcome.noise_level)
    return false;
  outcome.feature_tail_ratio = tail.ratio;
  outcome.feature_tail_rise = tail.rise;
  return true;
}

// Thin-sheet fairing (doc/algorithm.md, "Thin-sheet fairing"): the vertices of the faces
// whose neighbourhood spans a thin sheet on the loops' result (thin_sheet_faces(),
// thin_sheet_vertices()), but border and fixed ones, and their neighbours are faired from
// their input positions where the loops moved the sheet's vertices, as a group, beyond
// the noise: where their root mean square distance from the input is above the
// displacement bound. They go back to their input positions, and one implicit flow step
// of length dt from there, every other vertex held where the loops left it
// (curvature_flow_step()), fairs them: dt grows from
// curvature_flow_first_step times the squared mean edge length by
// curvature_flow_step_growth, at most curvature_flow_most_steps times, until their root
// mean square displacement from the input (along the vertex normals with
// `along_normals`, as the loop's bound) reaches the root mean square bound, and the
// positions go back between the two last steps to where it equals it (the discrepancy
// principle, as in the curvature-flow fallback); a vertex farther from its input than
// the displacement bound is brought back onto it. Records the vertices faired in the
// outcome; nothing changes when the first step does not converge.
template <typename ConcurrencyTag>
void fair_thin_sheets(Working_arrays& wm, const Compressed_rows& neighbors, const std::vector<unsigned char>& on_border,
                      const Anchors& anchors, bool along_normals, Feature_preserving_smoothing_result& outcome)
{
  const std::size_t n = wm.positions.size();
  Face_geometry geometry;
  compute_face_geometry<ConcurrencyTag>(wm.triangles, wm.positions, geometry, false);
  std::vector<unsigned char> marked;
  if(!thin_sheet_vertices(wm.triangles, thin_sheet_faces<ConcurrencyTag>(neighbors, geometry.normals), n, marked))
    return;
  if(!(rms_displacement(wm.positions, anchors, {}, flow_held_vertices(wm, on_border, &marked)) >
       outcome.displacement_bound))
    return;
  // the faired vertices: the sheet's and their neighbours (the corners of their faces),
  // but border and fixed ones (flow_held_vertices())
  std::vector<unsigned char> around = marked;
  for(const Triangle& t : wm.triangles)
    if(marked[t[0]] || marked[t[1]] || marked[t[2]])
      for(Index v : t)
        around[v] = 1;
  const std::vector<unsigned char> held = flow_held_vertices(wm, on_border, &around);
  std::vector<Vec3> start = wm.positions;
  for(std::size_t v = 0; v < n; ++v)
    if(!held[v])
      start[v] = anchors[v];
  const auto displacement = [&](const std::vector<Vec3>& positions) {
    return rms_flow_move<ConcurrencyTag>(wm, positions, anchors, on_border, held, along_normals);
  };
  std::vector<Vec3> current = start;
  const auto step = [&](double dt, const std::vector<Vec3>&, std::vector<Vec3>& next) {
    return curvature_flow_step(wm.triangles, wm.vertex_faces, start, held, dt, next);
  };
  if(flow_to_the_noise(wm.mean_edge_length, outcome.rms_displacement_bound, current, step, displacement) == 0)
    return;
  std::size_t faired = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(!held[v])
    {
      current[v] = within_bound(current[v], anchors[v], outcome.displacement_bound);
      ++faired;
    }
  wm.positions = std::move(current);
  outcome.thin_sheet_faired_vertices = faired;
}

// Volume restoration (doc/algorithm.md, "Volume restoration"): where the loops moved the
// vertices of a closed mesh (no border vertex), every vertex that may move goes along its
// unit normal by the one offset that gives the result the enclosed volume of the input
// (`anchors`), at most the root mean square bound (restore_enclosed_volume()): every
// vertex but the fixed ones and those on no face, none of them beyond the displacement
// bound from its input for it (one the untangling took beyond it, whose moves the bounds
// leave out, no farther). Records the offset in the outcome.
template <typename ConcurrencyTag>
void restore_the_input_volume(Working_arrays& wm, const std::vector<unsigned char>& on_border, const Anchors& anchors,
                              Feature_preserving_smoothing_result& outcome)
{
  if(!outcome.moved_vertices() || std::find(on_border.begin(), on_border.end(), 1) != on_border.end())
    return;
  const std::size_t n = wm.positions.size();
  const std::vector<Vec3> input = anchors.positions(n);
  std::vector<unsigned char> movable(n);
  std::vector<double> radii(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    movable[v] = !wm.is_fixed[v] && !wm.vertex_faces.row(v).empty();
    radii[v] = (std::max)(outcome.displacement_bound, length(wm.positions[v] - input[v]));
  }
  const double target = enclosed_volume<ConcurrencyTag>(wm.triangles, input);
  outcome.volume_restoration_offset = restore_enclosed_volume<ConcurrencyTag>(
    wm.triangles, wm.vertex_faces, movable, input, radii, target, outcome.rms_displacement_bound, wm.positions);
}

// The call: run_near_mean_first(), then, where the call may run again (may_run_again())
// with `curvature_flow_fallback` on an input whose noise level it estimated at
// curvature_flow_least_noise_level mean edge lengths or more, the curvature-flow
// fallback (run_curvature_flow_fallback()) where the loops took every move back or
// their result's feature tail ratio is below curved_surface_least_tail_ratio (a mesh too
// coarse for its creases, each face's neighbourhood spanning one) while the result still
// reads white_residual_most_reading of the input's noise level or more (below it the
// loops took the noise away, as on a smooth organic mesh). The bounds
// measure the moves from `input_points` (by local vertex, the points the positions were
// made of: positions[v] = input_points[v] - origin) when given, else from a copy of the
// positions, taken before the loop when a rerun or the fallback may need it and by the
// loop when its bounds do.
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result run_smoothing(Working_arrays& wm, const Compressed_rows& neighbors,
                                                  const Smoothing_settings& settings, std::vector<double>& measures,
                                                  const std::vector<Vec3>* input_points = nullptr)
{
  const bool may_rerun = may_rerun_curved_surface(settings);
  const bool near_mean_first = may_run_again(settings) && settings.near_mean;
  const bool may_flow = may_run_again(settings) && settings.curvature_flow_fallback;
  const bool may_fair = may_run_again(settings) && settings.thin_sheet_fairing;
  const bool may_restore = may_run_again(settings) && settings.volume_restoration;
  // the measure along the normals reads them: the loop's with the automatic bounds, the
  // low-pass candidate's hold, and the fallback, which holds them too
  const bool reads_border = (settings.rms_bound_along_normals && !settings.displacement_bound &&
                             !settings.rms_displacement_bound) ||
                            (may_rerun && settings.curved_surface_low_pass) || may_flow || may_fair || may_restore;
  const std::vector<unsigned char> on_border =
    reads_border ? border_vertices<ConcurrencyTag>(wm.triangles, wm.vertex_faces) : std::vector<unsigned char>{};
  std::vector<Vec3> input_positions;
  std::optional<Anchors> anchors;
  if(input_points)
    anchors = Anchors{input_points->data(), wm.origin};
  else if(may_rerun || near_mean_first || may_flow || may_fair || may_restore)
  {
    input_positions = wm.positions;
    anchors = Anchors{input_positions.data(), Vec3{}};
  }
  Feature_preserving_smoothing_result outcome = run_near_mean_first<ConcurrencyTag>(
    wm, neighbors, on_border, settings, measures, anchors ? &*anchors : nullptr);
  if(may_flow && takes_the_curvature_flow_fallback<ConcurrencyTag>(wm, neighbors, outcome))
  {
    run_curvature_flow_fallback<ConcurrencyTag>(wm, on_border, *anchors, settings.rms_bound_along_normals, outcome);
    return outcome;
  }
  if(may_fair && outcome.moved_vertices())
    fair_thin_sheets<ConcurrencyTag>(wm, neighbors, on_border, *anchors, settings.rms_bound_along_normals, outcome);
  if(may_restore)
    restore_the_input_volume<ConcurrencyTag>(wm, on_border, *anchors, outcome);
  return outcome;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
