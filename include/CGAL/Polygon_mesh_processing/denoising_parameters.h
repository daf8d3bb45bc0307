// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the feature-preserving smoothing package: the package's own
// tags, a pack class that chains them with CGAL's, and the free functions that start
// a chain or append package entries to a pack built with `CGAL::parameters`.

#ifndef CGAL_POLYGON_MESH_PROCESSING_DENOISING_PARAMETERS_H
#define CGAL_POLYGON_MESH_PROCESSING_DENOISING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <type_traits>

namespace CGAL {
namespace Polygon_mesh_processing {

/// \ingroup PkgFeaturePreservingSmoothingRef
/// The face-normal filter that `feature_preserving_smoothing()` applies before each
/// vertex update.
enum class Normal_filter
{
  FEATURE_WEIGHTED, ///< eqs. 10-11: the mean where the surface is smooth, the nearest normal at features (default)
  MEAN,             ///< eqs. 2-3: area-weighted mean over the 1-ring face neighbourhood
  ANGLE_MEDIAN,     ///< eq. 1: the neighbour normal with the least sum of angles to the others
  NEAREST,          ///< eq. 9: the neighbour normal nearest to the face's own
  BILATERAL,        ///< Zheng et al. 2011: weighted by area, centroid distance and normal difference
  GUIDED            ///< Zhang et al. 2015: bilateral, with the range weight on guidance normals (the mean normals of the most consistent patches)
};

/// \ingroup PkgFeaturePreservingSmoothingRef
/// The default of the named parameter `normal_filter_iterations` for `filter`: 2 for the
/// feature-weighted filter, 1 for the others (each filter's best measured in
/// doc/results.md; the paper's method is the feature-weighted filter with 1).
/// \param filter the normal filter
/// \returns the number of filter passes before each vertex update
constexpr unsigned int default_normal_filter_iterations(Normal_filter filter)
{
  return filter == Normal_filter::FEATURE_WEIGHTED ? 2 : 1;
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// The default of the named parameter `vertex_update_iterations` for `filter`: 10 for the
/// guided filter (Zhang et al. 2015 fit the vertices to each filtered normal field in 10
/// steps), 1 for the others (the paper's update).
/// \param filter the normal filter
/// \returns the number of vertex-update steps after each filter pass
constexpr unsigned int default_vertex_update_iterations(Normal_filter filter)
{
  return filter == Normal_filter::GUIDED ? 10 : 1;
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// The default of the named parameter `vertex_area_exponent` for `filter`: 3/4 for the
/// feature-weighted filter (its faces weigh A(T)^(3/4) in the vertex update, so that a
/// small face beside large ones holds its plane better; doc/algorithm.md, "The vertex
/// update's face weights"), 1 for the others (the paper's eq. 5, A(T); not measured with
/// them).
/// \param filter the normal filter
/// \returns the exponent of each face's area in the vertex update's weights
constexpr double default_vertex_area_exponent(Normal_filter filter)
{
  return filter == Normal_filter::FEATURE_WEIGHTED ? 0.75 : 1.0;
}

/// \ingroup PkgFeaturePreservingSmoothingRef
/// What a call of `feature_preserving_smoothing()` did: the values it chose (or was given)
/// and how many iterations ran. The filters read their sigmas from it.
struct Feature_preserving_smoothing_result
{
  unsigned int iterations = 0; ///< iterations run (fewer than asked when the tolerance, the root mean square bound or the residual correlation stopped the loop)
  double sigma = 0;            ///< sigma of eq. 11 used by the feature-weighted filter (given or automatic)
  double spatial_sigma = 0;    ///< the bilateral filter's centroid-distance sigma (given or automatic)
  double range_sigma = 0;      ///< the bilateral filter's normal-difference sigma (given or automatic)
  double noise_level = 0;      ///< the estimated noise level of the input, a length (0 when `displacement_bound` was given)
  double displacement_bound = 0; ///< the largest distance a vertex was allowed to move (given or automatic)
  double rms_displacement_bound = 0; ///< the largest root mean square distance of the vertices from their input positions, given or automatic (with `rms_bound_along_normals`, automatic: of their moves along the normals)
  /// faces of the input folded against their neighbours (counted when `fold_untangling` > 0)
  std::size_t folded_faces = 0;
  /// the noise level estimated on the result, which the residual-noise correction took for
  /// the clean surface's own reading (0 when the correction did not run)
  double residual_noise_level = 0;
  /// the residual correlation after the last iteration (`residual_correlation_stop`; 0 when that stop was
  /// not in use)
  double residual_correlation = 0;
  /// the feature tail ratio of the result of a loop the residual correlation stop ended or that ran every
  /// iteration without the root mean square bound (the 90th percentile of the
  /// feature measure s over its median; 0 when not measured: no such stop, `curved_surface_sigma_factor`
  /// 1, another filter, a given sigma or bound)
  double feature_tail_ratio = 0;
  /// the rise of that result's feature tail, its 95th percentile over its 90th (measured with
  /// `feature_tail_ratio`; 0 when not measured). Above 100 flat patches meet at a few sharp edges,
  /// whose faces, fewer than a tenth of all, hold the tail: the call does not rerun at the
  /// curved-surface sigma but with more vertex-update steps (`flat_patch_rerun`)
  double feature_tail_rise = 0;
  /// whether the call ran again from the input with `curved_surface_sigma_factor` times the automatic
  /// sigma (`sigma` is then that multiple), the feature tail ratio having read a smoothly curved surface
  bool curved_surface_rerun = false;
  /// whether the call ran again from the input with 3 vertex-update steps per iteration instead, the
  /// feature tail having risen above 100 (flat patches meeting at a few sharp edges; the same
  /// conditions as the curved-surface rerun, and not when `vertex_update_iterations` was already 3 or more)
  bool flat_patch_rerun = false;
  /// the steps of the low-pass filter the call returned instead of the rerun's result (0: the rerun's
  /// result, or no rerun), the generalised cross-validation having scored the filter better, its steps
  /// those of least normal-error risk (`curved_surface_low_pass`)
  unsigned int low_pass_steps = 0;
  /// whether the loop raised both automatic bounds by 1.5, the root mean square bound having stopped it while
  /// what it took away was still white and the result read less than a quarter of the input's noise level
  /// (`white_residual_bound_raise`; `displacement_bound` and `rms_displacement_bound` are then the raised ones)
  bool bounds_raised = false;
  /// whether the residual correlation stop ended the loop of the near mean (`near_mean`) and the call
  /// ran again from the input with the nearest normal of eq. 9 (the other fields are that run's)
  bool nearest_normal_rerun = false;
  /// the share of the faces' guidance normals (the mean normal of the most consistent patch around each
  /// face, as in the guided filter) in the feature side of the near mean's loop: 0 up to an estimated noise
  /// level of 0.3 mean edge lengths, 1 from 0.31 on, linear between (`high_noise_guidance`)
  double high_noise_guidance = 0;
  /// the steps of the implicit mean curvature flow from the input whose result the call returned, its loops
  /// having taken every move back from an input it read noise on, or left a result too coarse for its
  /// creases that still read noise (`curvature_flow_fallback`; 0: no such flow)
  unsigned int curvature_flow_steps = 0;
  /// the vertices by thin sheets and their neighbours that the call faired from their input positions after
  /// its loops, the loops having moved the sheets' vertices, as a group, farther than the displacement bound
  /// (`thin_sheet_fairing`; 0: none)
  std::size_t thin_sheet_faired_vertices = 0;
  /// the distance every vertex of a closed mesh moved along its normal after the loops, so that the
  /// result encloses the input's volume (`volume_restoration`; negative: inwards; 0: none)
  double volume_restoration_offset = 0;

  /// \brief whether the call moved any vertex.
  /// \return `true` when an iteration ran and the root mean square bound let the vertices
  /// move, or the curvature-flow fallback moved them; `false` otherwise (a bound of 0,
  /// which the residual-noise correction leaves on a clean coarse mesh, takes every move
  /// back), and then the positions stay bit for bit
  bool moved_vertices() const { return (iterations > 0 && rms_displacement_bound > 0) || curvature_flow_steps > 0; }
};

/// Tags of the package's own named parameters. They live here, not in
/// `CGAL::internal_np`, so that they never collide with CGAL's list.
namespace denoising_np {
/// tag of the named parameter `sigma`
enum sigma_t { sigma /**< the tag's only value */ };
/// tag of the named parameter `normal_filter`
enum normal_filter_t { normal_filter /**< the tag's only value */ };
/// tag of the named parameter `vertex_update_iterations`
enum vertex_update_iterations_t { vertex_update_iterations /**< the tag's only value */ };
/// tag of the named parameter `convergence_tolerance`
enum convergence_tolerance_t { convergence_tolerance /**< the tag's only value */ };
/// tag of the named parameter `normal_filter_iterations`
enum normal_filter_iterations_t { normal_filter_iterations /**< the tag's only value */ };
/// tag of the named parameter `spatial_sigma`
enum spatial_sigma_t { spatial_sigma /**< the tag's only value */ };
/// tag of the named parameter `range_sigma`
enum range_sigma_t { range_sigma /**< the tag's only value */ };
/// tag of the named parameter `tangential_smoothing`
enum tangential_smoothing_t { tangential_smoothing /**< the tag's only value */ };
/// tag of the named parameter `tangential_along_features`
enum tangential_along_features_t { tangential_along_features /**< the tag's only value */ };
/// tag of the named parameter `fold_untangling`
enum fold_untangling_t { fold_untangling /**< the tag's only value */ };
/// tag of the named parameter `vertex_area_exponent`
enum vertex_area_exponent_t { vertex_area_exponent /**< the tag's only value */ };
/// tag of the named parameter `residual_noise_correction`
enum residual_noise_correction_t { residual_noise_correction /**< the tag's only value */ };
/// tag of the named parameter `clean_surface_reading_factor`
enum clean_surface_reading_factor_t { clean_surface_reading_factor /**< the tag's only value */ };
/// tag of the named parameter `residual_correlation_stop`
enum residual_correlation_stop_t { residual_correlation_stop /**< the tag's only value */ };
/// tag of the named parameter `curved_surface_sigma_factor`
enum curved_surface_sigma_factor_t { curved_surface_sigma_factor /**< the tag's only value */ };
/// tag of the named parameter `curved_surface_low_pass`
enum curved_surface_low_pass_t { curved_surface_low_pass /**< the tag's only value */ };
/// tag of the named parameter `curved_surface_rerun_at_iteration_limit`
enum curved_surface_rerun_at_iteration_limit_t { curved_surface_rerun_at_iteration_limit /**< the tag's only value */ };
/// tag of the named parameter `rms_bound_along_normals`
enum rms_bound_along_normals_t { rms_bound_along_normals /**< the tag's only value */ };
/// tag of the named parameter `near_mean`
enum near_mean_t { near_mean /**< the tag's only value */ };
/// tag of the named parameter `white_residual_bound_raise`
enum white_residual_bound_raise_t { white_residual_bound_raise /**< the tag's only value */ };
/// tag of the named parameter `correlation_leaves_out_thin_sheets`
enum correlation_leaves_out_thin_sheets_t { correlation_leaves_out_thin_sheets /**< the tag's only value */ };
/// tag of the named parameter `curvature_flow_fallback`
enum curvature_flow_fallback_t { curvature_flow_fallback /**< the tag's only value */ };
/// tag of the named parameter `thin_sheet_fairing`
enum thin_sheet_fairing_t { thin_sheet_fairing /**< the tag's only value */ };
/// tag of the named parameter `volume_restoration`
enum volume_restoration_t { volume_restoration /**< the tag's only value */ };
/// tag of the named parameter `high_noise_guidance`
enum high_noise_guidance_t { high_noise_guidance /**< the tag's only value */ };
/// tag of the named parameter `displacement_bound`
enum displacement_bound_t { displacement_bound /**< the tag's only value */ };
/// tag of the named parameter `rms_displacement_bound`
enum rms_displacement_bound_t { rms_displacement_bound /**< the tag's only value */ };
/// tag of the named parameter `count_untangling_in_bounds`
enum count_untangling_in_bounds_t { count_untangling_in_bounds /**< the tag's only value */ };
/// tag of the named parameter `face_feature_measure_map`
enum face_feature_measure_map_t { face_feature_measure_map /**< the tag's only value */ };
} // namespace denoising_np

// Every entry a `Denoising_parameters` pack can chain: the package's tags and the CGAL
// tags that `feature_preserving_smoothing()` documents. X(tag type, member name).
#define CGAL_PMP_DENOISING_PACKAGE_PARAMETERS(X)                                        \
  X(CGAL::Polygon_mesh_processing::denoising_np::sigma_t, sigma)                         \
  X(CGAL::Polygon_mesh_processing::denoising_np::normal_filter_t, normal_filter)         \
  X(CGAL::Polygon_mesh_processing::denoising_np::vertex_update_iterations_t,             \
    vertex_update_iterations)                                                            \
  X(CGAL::Polygon_mesh_processing::denoising_np::convergence_tolerance_t,                \
    convergence_tolerance)                                                               \
  X(CGAL::Polygon_mesh_processing::denoising_np::normal_filter_iterations_t,             \
    normal_filter_iterations)                                                            \
  X(CGAL::Polygon_mesh_processing::denoising_np::spatial_sigma_t, spatial_sigma)         \
  X(CGAL::Polygon_mesh_processing::denoising_np::range_sigma_t, range_sigma)             \
  X(CGAL::Polygon_mesh_processing::denoising_np::tangential_smoothing_t, tangential_smoothing) \
  X(CGAL::Polygon_mesh_processing::denoising_np::tangential_along_features_t, tangential_along_features) \
  X(CGAL::Polygon_mesh_processing::denoising_np::fold_untangling_t, fold_untangling)     \
  X(CGAL::Polygon_mesh_processing::denoising_np::vertex_area_exponent_t, vertex_area_exponent) \
  X(CGAL::Polygon_mesh_processing::denoising_np::displacement_bound_t, displacement_bound) \
  X(CGAL::Polygon_mesh_processing::denoising_np::rms_displacement_bound_t, rms_displacement_bound) \
  X(CGAL::Polygon_mesh_processing::denoising_np::count_untangling_in_bounds_t, count_untangling_in_bounds) \
  X(CGAL::Polygon_mesh_processing::denoising_np::residual_noise_correction_t, residual_noise_correction) \
  X(CGAL::Polygon_mesh_processing::denoising_np::clean_surface_reading_factor_t,         \
    clean_surface_reading_factor)                                                        \
  X(CGAL::Polygon_mesh_processing::denoising_np::residual_correlation_stop_t, residual_correlation_stop) \
  X(CGAL::Polygon_mesh_processing::denoising_np::curved_surface_sigma_factor_t, curved_surface_sigma_factor) \
  X(CGAL::Polygon_mesh_processing::denoising_np::curved_surface_low_pass_t, curved_surface_low_pass) \
  X(CGAL::Polygon_mesh_processing::denoising_np::curved_surface_rerun_at_iteration_limit_t,  \
    curved_surface_rerun_at_iteration_limit)                                             \
  X(CGAL::Polygon_mesh_processing::denoising_np::rms_bound_along_normals_t, rms_bound_along_normals) \
  X(CGAL::Polygon_mesh_processing::denoising_np::near_mean_t, near_mean)                 \
  X(CGAL::Polygon_mesh_processing::denoising_np::white_residual_bound_raise_t, white_residual_bound_raise) \
  X(CGAL::Polygon_mesh_processing::denoising_np::correlation_leaves_out_thin_sheets_t,   \
    correlation_leaves_out_thin_sheets)                                                  \
  X(CGAL::Polygon_mesh_processing::denoising_np::curvature_flow_fallback_t, curvature_flow_fallback) \
  X(CGAL::Polygon_mesh_processing::denoising_np::thin_sheet_fairing_t, thin_sheet_fairing) \
  X(CGAL::Polygon_mesh_processing::denoising_np::volume_restoration_t, volume_restoration) \
  X(CGAL::Polygon_mesh_processing::denoising_np::high_noise_guidance_t, high_noise_guidance) \
  X(CGAL::Polygon_mesh_processing::denoising_np::face_feature_measure_map_t,             \
    face_feature_measure_map)

#define CGAL_PMP_DENOISING_CGAL_PARAMETERS(X)                                           \
  X(CGAL::internal_np::number_of_iterations_t, number_of_iterations)                     \
  X(CGAL::internal_np::vertex_point_t, vertex_point_map)                                 \
  X(CGAL::internal_np::geom_traits_t, geom_traits)                                       \
  X(CGAL::internal_np::vertex_is_constrained_t, vertex_is_constrained_map)               \
  X(CGAL::internal_np::edge_is_constrained_t, edge_is_constrained_map)                   \
  X(CGAL::internal_np::face_index_t, face_index_map)                                     \
  X(CGAL::internal_np::vertex_index_t, vertex_index_map)                                 \
  X(CGAL::internal_np::callback_t, callback)

/// \ingroup PkgFeaturePreservingSmoothingRef
/// A named-parameter pack that is a `CGAL::Named_function_parameters` (so CGAL's
/// `get_parameter()` and `choose_parameter()` read it) and whose members chain both
/// the package's parameters and the CGAL parameters of `feature_preserving_smoothing()`.
/// Users never name this type: they start a chain with a free function of
/// `denoising_parameters` or with `denoising_parameters::combine()`.
///
/// Its members, each taking the parameter's value and returning the longer chain, are
/// the package's `sigma()`, `normal_filter()`, `vertex_update_iterations()`,
/// `convergence_tolerance()`, `normal_filter_iterations()`, `spatial_sigma()`,
/// `range_sigma()`, `tangential_smoothing()`, `tangential_along_features()`, `fold_untangling()`,
/// `vertex_area_exponent()`, `displacement_bound()`,
/// `rms_displacement_bound()`, `count_untangling_in_bounds()`, `residual_noise_correction()`, `clean_surface_reading_factor()`,
/// `residual_correlation_stop()`, `curved_surface_sigma_factor()`, `curved_surface_low_pass()`,
/// `curved_surface_rerun_at_iteration_limit()`, `rms_bound_along_normals()`,
/// `near_mean()`, `white_residual_bound_raise()`, `correlation_leaves_out_thin_sheets()`,
/// `curvature_flow_fallback()`, `thin_sheet_fairing()`, `volume_restoration()`, `high_noise_guidance()` and
/// `face_feature_measure_map()`, and CGAL's
/// `number_of_iterations()`, `vertex_point_map()`, `geom_traits()`,
/// `vertex_is_constrained_map()`, `edge_is_constrained_map()`, `face_index_map()`,
/// `vertex_index_map()` and `callback()`; `feature_preserving_smoothing()` documents
/// what each one means.
///
/// \tparam T the type of the value of the last entry
/// \tparam Tag the tag of the last entry
/// \tparam Base the pack of the entries before it
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Denoising_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  using Cgal_pack = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Denoising_parameters<T, Tag, Base>;

  Denoising_parameters(const T& v) : Cgal_pack(v) {}
  Denoising_parameters(const T& v, const Base& b) : Cgal_pack(v, b) {}

#define CGAL_PMP_DENOISING_MEMBER(TagType, name)                                        \
  template <typename K>                                                                  \
  Denoising_parameters<K, TagType, self> name(const K& k) const                          \
  {                                                                                      \
    return Denoising_parameters<K, TagType, self>(k, *this);                             \
  }
  CGAL_PMP_DENOISING_PACKAGE_PARAMETERS(CGAL_PMP_DENOISING_MEMBER)
  CGAL_PMP_DENOISING_CGAL_PARAMETERS(CGAL_PMP_DENOISING_MEMBER)
#undef CGAL_PMP_DENOISING_MEMBER
  /// \endcond
};

/// \ingroup PkgFeaturePreservingSmoothingRef
/// Free functions that start a chain of named parameters, e.g.
/// `denoising_parameters::sigma(0.05).normal_filter(Normal_filter::MEAN).number_of_iterations(10)`.
/// There is one starter per member of `Denoising_parameters`, with the same name.
namespace denoising_parameters {

/// \cond SKIP_IN_MANUAL

#define CGAL_PMP_DENOISING_STARTER(TagType, name)                                       \
  template <typename K>                                                                  \
  Denoising_parameters<K, TagType> name(const K& k)                                      \
  {                                                                                      \
    return Denoising_parameters<K, TagType>(k);                                          \
  }
CGAL_PMP_DENOISING_PACKAGE_PARAMETERS(CGAL_PMP_DENOISING_STARTER)
CGAL_PMP_DENOISING_CGAL_PARAMETERS(CGAL_PMP_DENOISING_STARTER)
#undef CGAL_PMP_DENOISING_STARTER

// the end of the recursion of the variadic `combine()`
template <typename Pack>
Pack combine(const Pack& pack)
{
  return pack;
}
/// \endcond

/// appends single-entry packs (as made by the free functions of this namespace) to
/// `pack`, typically one built with `CGAL::parameters`:
/// `combine(CGAL::parameters::number_of_iterations(5), denoising_parameters::sigma(0.1))`.
/// The result chains further with the members of `Denoising_parameters`.
///
/// \tparam Pack a `CGAL::Named_function_parameters` or `Denoising_parameters` pack
/// \tparam T the value type of the first entry to append
/// \tparam Tag the tag of the first entry to append
/// \tparam Rest further single-entry packs
/// \param pack the pack to extend
/// \param entry the first entry to append
/// \param rest the further entries, appended in order
/// \returns a pack holding the entries of `pack`, then `entry`, then `rest`
template <typename Pack, typename T, typename Tag, typename... Rest>
auto combine(const Pack& pack,
             const Denoising_parameters<T, Tag, CGAL::internal_np::No_property>& entry,
             const Rest&... rest)
{
  return combine(Denoising_parameters<T, Tag, Pack>(entry.v, pack), rest...);
}

} // namespace denoising_parameters

namespace internal {

template <typename T, typename Tag, typename Base>
std::true_type is_named_function_parameters_impl(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type is_named_function_parameters_impl(...);

// True for every named-parameter pack, CGAL's or the package's: guards overloads whose
// first argument could otherwise bind a pack held in a non-const variable.
template <typename T>
constexpr bool is_named_function_parameters =
  decltype(is_named_function_parameters_impl(static_cast<std::remove_reference_t<T>*>(nullptr)))::value;

} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DENOISING_PARAMETERS_H
