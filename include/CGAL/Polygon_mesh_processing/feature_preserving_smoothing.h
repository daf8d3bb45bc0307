// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature-preserving smoothing of triangle meshes after "Shape smoothing with feature
// preserving weighted filters": face normals are filtered over 1-ring face
// neighbourhoods (the mean where the surface is smooth, the nearest normal at sharp
// features, blended by a feature measure), then vertices are moved to fit them.

#ifndef CGAL_POLYGON_MESH_PROCESSING_FEATURE_PRESERVING_SMOOTHING_H
#define CGAL_POLYGON_MESH_PROCESSING_FEATURE_PRESERVING_SMOOTHING_H

#include <CGAL/Polygon_mesh_processing/denoising_parameters.h>
#include <CGAL/Polygon_mesh_processing/face_feature_measure.h>
#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/face_normal_filters.h>
#include <CGAL/Polygon_mesh_processing/fit_vertices_to_face_normals.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/smoothing_loop.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/index_maps.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/locality.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/mesh_triangles.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/named_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/working_mesh.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <functional>
#include <optional>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief smooths the shape of a triangle mesh while keeping its sharp edges and corners,
/// by filtering face normals and moving vertices to fit them.
///
/// Each iteration (section 3 of the paper) computes, for every face T, the area-weighted
/// mean normal m(T) of its 1-ring face neighbourhood (eqs. 2-3), the neighbour normal
/// nearest to its own e(T) (eq. 9) and the feature measure s(T) (eqs. 7-8), blends them
/// with the Gaussian weight W(s) (eqs. 10-11), and then moves every vertex to fit the
/// filtered normals of its faces (eqs. 4-6, a Jacobi update). Connectivity never changes.
/// By default the blend takes the near mean, the mean normal of the nearest third of the
/// neighbourhood, in place of e(T) (`near_mean`).
/// By default the feature-weighted filter runs twice before each vertex update, the second
/// time over the normals the first left (`normal_filter_iterations`); the paper's method exactly is
/// `normal_filter_iterations(1)`. Other filters, the bilateral filter of Zheng et al.
/// 2011 and the guided filter of Zhang et al. 2015 among them, are chosen with `normal_filter`.
/// No vertex moves farther from its input position than `displacement_bound`, by default
/// four times the noise level estimated from the input, and the loop stops once the root
/// mean square distance of the vertices from their input positions reaches
/// `rms_displacement_bound`, by default 1.5 times that level: a mesh without noise comes
/// back as it went in (with `iterations` 0), a noisy one is smoothed only as far as its
/// noise explains, that level corrected afterwards by what the estimate still reads on
/// the result (`residual_noise_correction`); the loop also stops once what it took away stops
/// looking like noise, neighbouring vertices moving together (`residual_correlation_stop`;
/// it leaves out the faces beside a part thinner than their neighbourhood, whose vertices
/// the filter moves together from the first iteration: `correlation_leaves_out_thin_sheets`);
/// where the root mean square bound stops a loop whose residual is still white and whose
/// result reads little of the estimated level, the estimate read the noise low, and both
/// bounds grow by half, once (`white_residual_bound_raise`);
/// when that stop, or the last iteration before the root mean square bound, ends the loop
/// on a smoothly curved surface, the call runs again from the input with a larger sigma
/// (`curved_surface_sigma_factor`, `curved_surface_rerun_at_iteration_limit`), and weighs
/// that result against Taubin's lambda|mu low-pass filter from the input by generalised
/// cross-validation, the filter's steps chosen by an estimate of its normal error
/// (`curved_surface_low_pass`).
/// Where the loops take every move back from an input whose noise they estimated at 1%
/// of the mean edge length or more, or leave a result too coarse for its creases (long thin
/// triangles whose neighbourhoods span several facets) that still reads a quarter of that
/// noise, an implicit mean curvature flow from the input
/// smooths it until what it takes away turns correlated (or the vertices moved by twice
/// the estimated noise level), unless its first step takes away something other than
/// white noise (`curvature_flow_fallback`).
/// Where the loops moved the vertices beside a part thinner than their neighbourhood (the
/// rims of thin blades), as a group, farther from the input than the displacement bound,
/// those vertices and their neighbours go back to the input and one implicit flow step
/// fairs them, every other vertex held (`thin_sheet_fairing`).
/// On a closed mesh every vertex then moves along its normal by the one distance that
/// gives the result the input's enclosed volume back (`volume_restoration`).
/// At high noise (an estimate above 0.3 mean edge lengths) the near mean gives way to the
/// guided filter's guidance normals (`high_noise_guidance`).
/// Faces folded over by the noise are turned
/// back (`fold_untangling`). The vertex update of the feature-weighted filter weighs each
/// face by its area to the power 3/4, not by its area, so that small faces beside large ones
/// keep their planes (`vertex_area_exponent`). The paper's method lets vertices move freely
/// (`displacement_bound(infinity)`), weighs by the area (`vertex_area_exponent(1)`) and has
/// neither `tangential_smoothing` nor `fold_untangling`, nor the `near_mean`.
/// Only vertices move whose faces all belong to `faces` and that are not constrained;
/// border vertices move too (along face normals only, so a border never shrinks inward).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; the parallel result equals the sequential one.
/// \tparam FaceRange a model of `Range` with value type `face_descriptor`
/// \tparam TriangleMesh a model of `MutableFaceGraph`, of triangles
/// \tparam NamedParameters a sequence of named parameters
///
/// \param faces the faces to smooth; faces of degree other than three are left alone
/// \param tmesh the mesh `faces` belong to
/// \param np an optional sequence of named parameters among the ones listed below; the
///        package's own come from `denoising_parameters` (see `combine()` to append them
///        to a `CGAL::parameters` chain). A numeric parameter or `normal_filter` may also
///        be given as a `std::optional`: an empty one is the same as leaving it out.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the number of normal-filter passes, each followed by the vertex update}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`30`, as in the paper}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_filter}
///     \cgalParamDescription{the face-normal filter}
///     \cgalParamType{`Normal_filter`}
///     \cgalParamDefault{`Normal_filter::FEATURE_WEIGHTED`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sigma}
///     \cgalParamDescription{sigma of the feature weight W(s) = exp(-s^2 / (2 sigma^2)) of eq. 11}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: 0.75 times the median feature measure s of the input's faces}
///     \cgalParamExtra{read by the feature-weighted filter only; larger values smooth more}
///   \cgalParamNEnd
///   \cgalParamNBegin{near_mean}
///     \cgalParamDescription{whether the feature-weighted filter blends the mean m(T) with the near mean
///                           instead of the nearest normal e(T) of eq. 9: the area-weighted mean of n(T) and
///                           of the normals of the nearest third of its neighbours (those at most the
///                           distance ||n(T) - n(U)|| of rank (N - 1) / 3 from it, counting from 0), which
///                           lie on T's side of a sharp edge and average its noise out where the nearest
///                           normal keeps one noisy neighbour's. Where the call may run again (the
///                           automatic sigma and bounds, the residual correlation stop), the residual
///                           correlation stop ending the near mean's loop sends the call back to the input
///                           with the nearest normal (the result's `nearest_normal_rerun`), its
///                           curved-surface rerun as before: the stop reads a surface whose curvature the
///                           loop began to flatten}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true` (doc/results.md, "The near mean": 14% less error on the regular CAD models
///                       and the published inputs); `false`: e(T), as in the paper}
///     \cgalParamExtra{read by the feature-weighted filter only; the rerun costs the near mean's iterations
///                     again, only where the stop fired}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_filter_iterations}
///     \cgalParamDescription{normal-filter passes before each vertex update, each filtering the normals
///                           the one before it left (Sun et al. 2007)}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`default_normal_filter_iterations(filter)`: 2 for the feature-weighted filter,
///                       1 for the others (measured in doc/results.md); the paper's method is 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{spatial_sigma}
///     \cgalParamDescription{sigma of the bilateral and guided filters' weight of the distance between centroids}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: the mean distance between the centroids of neighbouring faces of the input}
///     \cgalParamExtra{read by `Normal_filter::BILATERAL` and `Normal_filter::GUIDED` only}
///   \cgalParamNEnd
///   \cgalParamNBegin{range_sigma}
///     \cgalParamDescription{sigma of the bilateral filter's weight of the distance between unit normals (the
///                           guided filter's: between guidance normals)}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: for `Normal_filter::BILATERAL` 4 times the median, over the input's faces,
///                       of the distance from a face's normal to the nearest normal of its neighbourhood; for
///                       `Normal_filter::GUIDED` 0.35, Zhang et al.'s value}
///     \cgalParamExtra{read by `Normal_filter::BILATERAL` and `Normal_filter::GUIDED` only; larger values
///                     smooth more}
///   \cgalParamNEnd
///   \cgalParamNBegin{tangential_smoothing}
///     \cgalParamDescription{after each vertex update, each free vertex also moves by this fraction of
///                           the part of (the area-weighted mean of its faces' centroids - the vertex)
///                           orthogonal to the mean filtered normal of its faces: it evens out the
///                           triangles, which removes the tangential part of noise in random directions}
///     \cgalParamType{double}
///     \cgalParamDefault{`0.02` (measured in doc/results.md: 6% less error than 0 over the benchmark, and
///                       far fewer faces folded over); `0` is the paper's vertex update}
///     \cgalParamExtra{larger values round sharp edges}
///   \cgalParamNEnd
///   \cgalParamNBegin{tangential_along_features}
///     \cgalParamDescription{whether that tangential move keeps to the features: it is mapped by
///                           (I + S / sin^2(20 degrees))^-1, S the spread of the vertex's faces' filtered
///                           normals across its tangent plane (their area-weighted mean of m m^T seen in that
///                           plane), so that a vertex beside a crease moves along it rather than across it
///                           (where the sides' normals are 40 degrees apart the move across is halved,
///                           further apart more) and a corner hardly moves, while on flat and gently curved
///                           parts the move is as before; where the vertex's smallest face has less than
///                           0.7 of its faces' mean area the map weakens, and from 0.35 down the move is
///                           as before (the move grows small faces); the fold untangling's moves stay whole}
///     \cgalParamType{bool}
///     \cgalParamDefault{`false`: the move orthogonal to the mean normal only. `true` has 0.7% less error
///                       over the benchmark (up to 12% on a CAD model of many short creases) but folds
///                       a few more faces near creases (measured in doc/results.md, "Tangential
///                       relaxation along the features")}
///     \cgalParamExtra{read only when `tangential_smoothing` is above 0}
///   \cgalParamNEnd
///   \cgalParamNBegin{fold_untangling}
///     \cgalParamDescription{the tangential relaxation weight, instead of `tangential_smoothing` when larger,
///                           of the vertices of faces folded against their neighbours (whose normal points
///                           away from the area-weighted sum of their neighbourhood's normals); such a
///                           face's target becomes the area-weighted mean of its unfolded neighbours'
///                           targets. Noise in random directions turns triangles over in the tangent
///                           plane, and moving vertices along normals can never turn them back}
///     \cgalParamType{double}
///     \cgalParamDefault{`0.25` (measured in doc/results.md); `0`: none, as in the paper}
///     \cgalParamExtra{the per-iteration cost is one more pass over the neighbourhoods}
///   \cgalParamNEnd
///   \cgalParamNBegin{displacement_bound}
///     \cgalParamDescription{no vertex ends farther than this distance from where it was: the
///                           result stays within the band of the input that noise can explain}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: 4 times the noise level estimated from the input (the smaller of a
///                       nearest-normal and a 2-ring quadric-fit estimate, see doc/algorithm.md), so that a
///                       mesh without noise is returned as it is; `std::numeric_limits<double>::infinity()`
///                       lets vertices move freely, as in the paper}
///   \cgalParamNEnd
///   \cgalParamNBegin{rms_displacement_bound}
///     \cgalParamDescription{the loop stops once the root mean square distance of the free vertices from
///                           their input positions exceeds this; the displacements of that last
///                           iteration are then scaled down onto it (the discrepancy principle: the
///                           result is not moved farther from the input than its noise explains)}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: 1.5 times the estimated noise level, when `displacement_bound` is
///                       automatic too (against the moves along the normals with
///                       `rms_bound_along_normals`); none when `displacement_bound` is given and this
///                       is not; `std::numeric_limits<double>::infinity()`: none}
///     \cgalParamExtra{the per-iteration cost is one pass over the vertices}
///   \cgalParamNEnd
///   \cgalParamNBegin{white_residual_bound_raise}
///     \cgalParamDescription{whether, with both bounds automatic and the residual correlation stop in use, the
///                           loop raises both bounds by 1.5, once, where the root mean square bound stops
///                           it while the estimate read the noise low: the residual correlation of the
///                           iteration before lies between -0.1 and the stop (what the loop takes away is
///                           still white, past the first iterations' roughest noise) and the noise level
///                           read on the positions is less than a quarter of the input's (what the estimate
///                           read was taken away: noise, not the surface's shape). The residual-noise
///                           correction then takes the raised factor too. The median the estimate reads
///                           under noise in random directions is that of a tail heavier than a
///                           Gaussian's, and reads low (the result's `bounds_raised`)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{costs one noise estimate on the positions where the bound is reached}
///   \cgalParamNEnd
///   \cgalParamNBegin{correlation_leaves_out_thin_sheets}
///     \cgalParamDescription{whether, with the feature-weighted filter and the residual correlation stop in
///                           use, the residual correlation leaves out every face whose neighbourhood holds a
///                           face by a thin sheet: a face whose neighbourhood has two normals more than about
///                           134 degrees apart, its normal farthest from the face's and another (the two
///                           sides of a part thinner than the neighbourhood, such as a turbine blade's rim,
///                           whose vertices the filter moves together from the first iteration, so that the
///                           stop would read them as the surface's own shape). Where such faces are more than
///                           half of the mesh (long thin triangles whose neighbourhoods span several
///                           facets), every face counts, as without it}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{the first feature-weighted pass of each iteration flags the faces as it walks the
///                     neighbourhoods (skipped where no normal lies more than 67 degrees from the
///                     face's); the flagged faces mark their corners; a byte per face and per vertex}
///   \cgalParamNEnd
///   \cgalParamNBegin{curvature_flow_fallback}
///     \cgalParamDescription{whether, with the feature-weighted filter and the automatic sigma, bounds and
///                           residual correlation stop, the call runs the curvature-flow fallback where its
///                           loops took every move back from an input whose estimated noise level is at
///                           least 1% of the mean edge length, or where their result's feature tail ratio (the 90th percentile of s over its
///                           median) is below 3, a mesh too coarse for its creases, and the noise level
///                           estimated on it is still a quarter of the input's or more: implicit mean curvature
///                           flow steps (Desbrun et al. 1999, cotangent weights, lumped areas, border and
///                           constrained vertices held) from the input, each 1.5 times longer than the one
///                           before, until the residual correlation of what the flow took away reaches 0.3
///                           (neighbouring vertices moving together: it takes away shape, not noise) or the
///                           root mean square move of the vertices (along their normals with
///                           `rms_bound_along_normals`) reaches twice the estimated noise level, whichever
///                           comes first, then back along the last step to that limit, no vertex farther
///                           than `displacement_bound`.
///                           Nothing changes where the first step's residual correlation is above 0.1 (the
///                           flow would take away the surface's own curvature, not white noise)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{each step solves a sparse system of the vertices by conjugate gradients; typically
///                     8 to 12 steps where it runs, one where its first step stops it}
///   \cgalParamNEnd
///   \cgalParamNBegin{volume_restoration}
///     \cgalParamDescription{whether, with the feature-weighted filter and the automatic sigma, bounds and
///                           residual correlation stop, where the loops' result is the call's (no
///                           curvature-flow fallback) and they moved the vertices of a closed mesh (no border
///                           edge), every vertex that may move (not constrained) goes along its unit
///                           area-weighted normal, held within `displacement_bound` from its input, by the
///                           one distance t that gives the result the enclosed volume of the input (V(t) =
///                           1/6 sum over faces of a . (b x c), Newton's steps from t = 0), |t| at most the
///                           root mean square bound: the loops' smoothing takes the noise away but shrinks
///                           what it rounds, thin parts most. The result's `volume_restoration_offset` is t}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{a few passes over the faces; nothing on a mesh with a border or where nothing moved}
///   \cgalParamNEnd
///   \cgalParamNBegin{thin_sheet_fairing}
///     \cgalParamDescription{whether, with the feature-weighted filter and the automatic sigma, bounds and
///                           residual correlation stop, where the loops' result is the call's (no
///                           curvature-flow fallback), the call fairs the vertices of the faces whose
///                           neighbourhood spans a thin sheet on that result (two of its normals more than
///                           134 degrees apart, as for `correlation_leaves_out_thin_sheets`) and their
///                           neighbours, border and constrained vertices left out, where the root mean square
///                           distance of the sheet's vertices from the input is above `displacement_bound`:
///                           the loops moved them, as a group, beyond the noise. They go back to their input
///                           positions, and one implicit mean curvature
///                           flow step from there (cotangent weights of those positions, lumped areas, every
///                           other vertex held where the loops left it) fairs them, its length growing from
///                           0.001 squared mean edge lengths by 1.5 until their root mean square move from the
///                           input (along their normals with `rms_bound_along_normals`) reaches the root mean
///                           square bound, then back between the last two lengths to it, no vertex farther
///                           than `displacement_bound`. The result's `thin_sheet_faired_vertices` counts them}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{one pass over the faces' neighbourhoods flags the faces; where the fairing runs, each
///                     length solves a sparse system of the vertices by conjugate gradients, typically 15
///                     to 20 lengths}
///   \cgalParamNEnd
///   \cgalParamNBegin{high_noise_guidance}
///     \cgalParamDescription{whether, with the feature-weighted filter and the `near_mean`, the feature side of
///                           eq. 10 takes in each face's guidance normal where the noise level estimated from
///                           the input is above 0.3 mean edge lengths: the area-weighted mean normal of the
///                           most consistent of the patches (a face and its neighbourhood) around the face, as
///                           the guided filter of Zhang et al. 2015 chooses it, blended with the near mean,
///                           its share growing linearly from 0 at 0.3 to 1 at 0.31 mean edge lengths. At
///                           such levels the noise tilts a face by 30 degrees or more and the nearest third
///                           of its neighbours' normals is mostly noise; the most consistent patch lies on
///                           one side of a crease. Up to 0.3 nothing changes}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{where it is used, each iteration first rates every face's patch (all pairs of its
///                     about 13 normals) and picks each face's guidance normal: the call takes about 3
///                     times as long; below 0.3 mean edge lengths of noise it costs nothing}
///   \cgalParamNEnd
///   \cgalParamNBegin{count_untangling_in_bounds}
///     \cgalParamDescription{whether both displacement bounds count the fold untangling's moves. By default
///                           they leave them out: the bounds measure each vertex from its input position
///                           plus the sum of its untangling moves, a sum itself held within
///                           `displacement_bound`, so that turning folded triangles back in the tangent
///                           plane does not use up the room the noise explains}
///     \cgalParamType{bool}
///     \cgalParamDefault{`false` (measured in doc/results.md); `true`: every move counts}
///     \cgalParamExtra{leaving them out costs one vector per vertex, from the first folded face on}
///   \cgalParamNEnd
///   \cgalParamNBegin{residual_noise_correction}
///     \cgalParamDescription{rounds of the residual-noise correction of the automatic root mean square
///                           bound: after the loop, the noise level estimated on the result (which the
///                           estimator reads on a clean but coarse, curved surface too) is taken for the
///                           clean surface's own reading (times `clean_surface_reading_factor`) and
///                           subtracted in quadrature from the input's estimate; the bound becomes 1.5
///                           times the difference and the result's displacements are scaled onto it when
///                           farther (towards the input positions, the fold untangling's sums with them).
///                           Each round reads the result the one before left}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`4` (measured in doc/results.md); `0`: none. Only with both bounds automatic}
///     \cgalParamExtra{each round costs about one iteration (a noise estimate); the rounds stop once the
///                     result lies within the bound, so a noisy mesh takes one}
///   \cgalParamNEnd
///   \cgalParamNBegin{clean_surface_reading_factor}
///     \cgalParamDescription{the residual-noise correction takes this many times the noise level read on
///                           the result for the clean surface's own reading: the loop flattens a clean
///                           but coarse surface too, so its result reads less than the clean surface
///                           would. Larger values leave more of a coarse, curved mesh as it is}
///     \cgalParamType{double, at least 0}
///     \cgalParamDefault{`1.5` (measured in doc/results.md); `1`: the result's reading as it is}
///   \cgalParamNEnd
///   \cgalParamNBegin{residual_correlation_stop}
///     \cgalParamDescription{stop after the first iteration whose residual correlation reaches this value:
///                           the correlation, in [-1/2, 1], of neighbouring vertices' displacements from
///                           their input positions along the face normals. What the loop takes away from
///                           noise independent from vertex to vertex is white (0); its first iterations
///                           take away the roughest part, which alternates between neighbours (below 0);
///                           once they flatten the surface's own curvature, neighbours move together
///                           (above 0). The result's correlation is `residual_correlation`}
///     \cgalParamType{double}
///     \cgalParamDefault{`0` (measured in doc/results.md); `std::numeric_limits<double>::infinity()`: none.
///                       Only with both bounds automatic}
///     \cgalParamExtra{the per-iteration cost is one pass over the faces}
///   \cgalParamNEnd
///   \cgalParamNBegin{curved_surface_sigma_factor}
///     \cgalParamDescription{when the residual correlation stop ended the loop, or every iteration ran
///                           without that stop and the root mean square bound, and the result reads as a
///                           smoothly curved surface (its feature tail ratio, the 90th percentile of the
///                           feature measure s over its median, between 3 and 12: `feature_tail_ratio` in
///                           the result; crisp creases make it larger, a mesh too coarse for its creases
///                           smaller; and its 95th percentile at most 100 times the 90th:
///                           `feature_tail_rise`, larger where a few sharp edges part flat patches),
///                           the call takes that result back and runs again from the input with this
///                           multiple of the automatic sigma: on a smoothly curved surface the automatic
///                           sigma takes the curvature for features and keeps noise. The result's
///                           `curved_surface_rerun` tells whether it ran; `sigma` is then the multiple.
///                           Where the rise is above 100 instead, the call runs again with 3 vertex-update
///                           steps per iteration (`flat_patch_rerun`: flat patches, which more steps
///                           smooth without rounding); `1` turns both reruns off}
///     \cgalParamType{double, positive}
///     \cgalParamDefault{`2` (measured in doc/results.md); `1`: no rerun. Only with the feature-weighted
///                       filter, the automatic sigma and both bounds automatic}
///     \cgalParamExtra{a rerun costs up to as many iterations again, only where the stop fired; the
///                     callback is then told the rerun's progress from the start}
///   \cgalParamNEnd
///   \cgalParamNBegin{curved_surface_low_pass}
///     \cgalParamDescription{whether the curved-surface rerun weighs its result against the lambda|mu
///                           low-pass filter of Taubin 1995 (0.5 and -0.53, the uniform umbrella) run from
///                           the input: both are scored by generalised cross-validation along the vertex
///                           normals (an estimate of the squared error against the noise-free surface, up
///                           to a constant, that needs no noise level: the residual over the square of one
///                           minus the degrees of freedom per vertex, these estimated with a fixed +-1 probe),
///                           the filter at its least score, and the call returns the better. The filter's
///                           steps (up to 200) are those of least normal-error risk: Stein's unbiased
///                           estimate of the Dirichlet form of the height error (its gradient across the
///                           faces, which is their normal error to first order) with the noise variance
///                           read at the step of least score; the filter's result held within the
///                           rerun's root mean square bound along the normals. The result's
///                           `low_pass_steps` tells how many steps it returned (0: the rerun's result)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true` (measured in doc/results.md); `false`: the rerun's result. Only where the
///                       rerun ran}
///     \cgalParamExtra{costs one more run of the rerun (its response to the probe) and the filter's steps,
///                     each two umbrella passes over the vertices for the positions and two for the probe}
///   \cgalParamNEnd
///   \cgalParamNBegin{curved_surface_rerun_at_iteration_limit}
///     \cgalParamDescription{whether the curved-surface rerun also follows a loop that ran all
///                           `number_of_iterations` without the residual correlation stop or the root mean
///                           square bound ending it: it stopped short of the noise as well, the small
///                           automatic sigma keeping the nearest normal's noise on a smoothly curved surface}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true` (measured in doc/results.md); `false`: only where the correlation stop
///                       ended the loop}
///     \cgalParamExtra{a rerun costs up to as many iterations again}
///   \cgalParamNEnd
///   \cgalParamNBegin{rms_bound_along_normals}
///     \cgalParamDescription{whether the automatic root mean square bound measures the moves along the
///                           normals instead of as distances: each free vertex's move from its input
///                           position (less its untangling sum) along the area-weighted mean of its faces'
///                           filtered normals in the loop, along the result's vertex normals in the
///                           residual-noise correction. The noise estimate the bound comes from reads the
///                           noise along the normals, and the tangential part of noise in random
///                           directions, which the loop also evens out, moves no vertex off a closed surface.
///                           A vertex on a border (on an edge of one face only) counts its whole move: its
///                           tangential move changes the shape of an open surface}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true` (doc/results.md, "The root mean square bound along the normals": in random
///                       directions 6% less error than as distances); only with the automatic bounds}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_update_iterations}
///     \cgalParamDescription{Jacobi vertex-update steps per normal-filter pass, with the same target normals}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`default_vertex_update_iterations(filter)`: 10 for `Normal_filter::GUIDED`
///                       (Zhang et al. 2015), 1 for the others, as in the paper}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_area_exponent}
///     \cgalParamDescription{the vertex update (eqs. 4-5) and its tangential relaxation weigh each face
///                           around a vertex by its area to this power: 1 is the paper's A(T), 0 gives
///                           every face the same weight (the vertex update of Sun et al. 2007); below 1
///                           a small face beside large ones (the wall of a step one face high, a sliver
///                           at a crease) holds its plane against theirs}
///     \cgalParamType{double, at least 0}
///     \cgalParamDefault{`default_vertex_area_exponent(filter)`: 3/4 for `Normal_filter::FEATURE_WEIGHTED`
///                       (0.8% less error over the benchmark than 1, measured in doc/results.md, "The
///                       vertex update's face weights"), 1 for the others}
///   \cgalParamNEnd
///   \cgalParamNBegin{convergence_tolerance}
///     \cgalParamDescription{stop before `number_of_iterations` when no vertex moved farther than this
///                           fraction of the mean edge length in an iteration}
///     \cgalParamType{double}
///     \cgalParamDefault{`0`: run every iteration}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_feature_measure_map}
///     \cgalParamDescription{receives the feature measure s of eq. 7 of every face of `faces`, as
///                           computed in the last iteration}
///     \cgalParamType{a model of `WritablePropertyMap` with `face_descriptor` as key and `double` as value}
///     \cgalParamDefault{unused}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{called after each iteration with the fraction of iterations done;
///                           returning `false` stops the smoothing there, with the mesh as that
///                           iteration left it}
///     \cgalParamType{a model of `std::function<bool(double)>`, as in CGAL's point-set functions}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamType{a model of `ReadWritePropertyMap` with `vertex_descriptor` as key and
///                    `geom_traits::Point_3` as value}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{a property map telling which vertices never move}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and `bool` as value}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{a property map telling which edges normals are never averaged across,
///                           such as the output of `detect_sharp_edges()`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `bool` as value}
///     \cgalParamDefault{no edge is constrained}
///     \cgalParamExtra{unlike in `angle_and_area_smoothing()`, the endpoints of a constrained edge still move}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map giving each face a unique index in `[0, num_faces(tmesh))`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and `std::size_t` as value}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map giving each vertex a unique index in `[0, num_vertices(tmesh))`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and `std::size_t` as value}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the number of iterations run and the sigma used
///
/// Complexity: O(F k) time per iteration for F faces and neighbourhoods of k faces
/// (k is about 13 on a regular mesh; the angle-median filter is O(F k^2)), O(F k) memory;
/// at most 3 `number_of_iterations` iterations with the curved-surface rerun and its
/// low-pass candidate (the rerun, its probe run), plus up to 200 low-pass steps of O(V)
/// each for V vertices; where the curvature-flow fallback runs, up to 40 flow steps, each
/// a conjugate-gradient solve of O(V) per iteration (at most 1000 iterations).
///
/// \pre `tmesh` is a triangle mesh; the kernel has inexact constructions (e.g.
///      `Exact_predicates_inexact_constructions_kernel`).
///
/// \sa `angle_and_area_smoothing()`, `smooth_shape()`, `tangential_relaxation()`,
///     `detect_sharp_edges()`, `compute_face_neighborhoods()`, `fit_vertices_to_face_normals()`
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_function_parameters<TriangleMesh>>>
Feature_preserving_smoothing_result
feature_preserving_smoothing(const FaceRange& faces, TriangleMesh& tmesh,
                             const NamedParameters& np = parameters::default_values())
{
  namespace fps = internal::Feature_preserving_smoothing;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Point = typename GT::Point_3;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tmesh));
  auto vcm = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                              Static_boolean_property_map<vertex_descriptor, false>());
  auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                              Static_boolean_property_map<edge_descriptor, false>());
  const auto vim = fps::vertex_index_map_of(tmesh, np);
  const auto fim = fps::face_index_map_of(tmesh, np);

  const fps::Smoothing_settings settings = fps::smoothing_settings_of(np);
  constexpr bool want_measures = !is_default_parameter<NamedParameters, denoising_np::face_feature_measure_map_t>::value;

  // a whole manifold mesh without constrained edges needs no halfedge walk
  if(std::optional<fps::Triangle_input> input = fps::whole_mesh_triangles(faces, tmesh, vpm, vcm, ecm, vim, fim))
  {
    std::vector<double> measures;
    const Feature_preserving_smoothing_result outcome =
      fps::smooth_triangles<ConcurrencyTag>(*input, settings, want_measures ? &measures : nullptr);
    if(outcome.moved_vertices())
      for(auto v : vertices(tmesh))
        if(!input->is_constrained[get(vim, v)] && halfedge(v, tmesh) != boost::graph_traits<TriangleMesh>::null_halfedge())
        {
          const fps::Vec3& p = input->points[get(vim, v)];
          put(vpm, v, Point(p.x, p.y, p.z));
        }
    if constexpr(want_measures)
    {
      auto measure_map = get_parameter(np, denoising_np::face_feature_measure_map);
      std::size_t t = 0;
      for(auto f : faces)
        put(measure_map, f, measures[t++]);
    }
    return outcome;
  }

  // only CGAL's tags go into CGAL's functions; the faces numbered for locality
  const auto neighborhoods = compute_face_neighborhoods(fps::in_locality_order(faces, tmesh, vpm), tmesh,
                                                        parameters::edge_is_constrained_map(ecm).face_index_map(fim));
  fps::Working_mesh<TriangleMesh> wm =
    fps::make_working_mesh(tmesh, neighborhoods.faces(), vpm, vcm, vim, fim);

  std::vector<double> measures;
  const Feature_preserving_smoothing_result outcome =
    fps::run_smoothing<ConcurrencyTag>(wm, neighborhoods.rows(), settings, measures);
  if(outcome.moved_vertices()) // else the positions stay bit for bit
    fps::write_positions<TriangleMesh, decltype(vpm), Point>(wm, vpm);

  if constexpr(want_measures)
  {
    auto measure_map = get_parameter(np, denoising_np::face_feature_measure_map);
    for(std::size_t i = 0; i < neighborhoods.size(); ++i)
      put(measure_map, neighborhoods.face(i), measures.empty() ? 0.0 : measures[i]);
  }
  return outcome;
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// \brief smooths all faces of `tmesh`; see the overload with a face range for the
/// method and its named parameters.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`
/// \tparam TriangleMesh a model of `MutableFaceGraph`, of triangles
/// \tparam NamedParameters a sequence of named parameters
/// \param tmesh the mesh to smooth
/// \param np optional named parameters, those of the overload with a face range
/// \returns the number of iterations run and the sigma used
///
/// `PMP::feature_preserving_smoothing(mesh)` is the whole method with its defaults: 30
/// iterations of two feature-weighted filter passes and one vertex update, with the
/// automatic sigma.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<internal::is_named_function_parameters<NamedParameters>>>
Feature_preserving_smoothing_result
feature_preserving_smoothing(TriangleMesh& tmesh, const NamedParameters& np = parameters::default_values())
{
  return feature_preserving_smoothing<ConcurrencyTag>(faces(tmesh), tmesh, np);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_FEATURE_PRESERVING_SMOOTHING_H
