// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The per-face kernels of the paper's normal filters and feature measure, over flat
// arrays. Face i's neighbourhood N(T) \ {T} is `neighbors`; a degenerate face has a
// zero normal and a zero area and is skipped wherever it appears as a neighbour.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NORMAL_FILTERS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_NORMAL_FILTERS_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compiler_pragmas.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/sorting_network.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// eqs. 2-3: the area-weighted mean m(T) of the normals of N(T), T included, with
// w(S) = 1, normalised. Opposite normals that cancel leave n(T) itself.
inline Vec3 mean_normal(std::size_t i, Index_row neighbors,
                        const std::vector<Vec3>& normals, const std::vector<double>& areas)
{
  if(is_zero(normals[i]))
    return Vec3{};
  Vec3 sum = areas[i] * normals[i];
  double total_area = areas[i];
  for(Index j : neighbors)
  {
    sum += areas[j] * normals[j];
    total_area += areas[j];
  }
  const Vec3 m = normalized_or_zero(sum, min_normal_length * total_area);
  return is_zero(m) ? normals[i] : m;
}

// eq. 9: e_i, the normal n_j of N(T) \ {T} nearest to n_i (the first of equals); n_i
// itself when T has no usable neighbour. The nearest is tracked by index, without a
// branch: which neighbour is nearest is as good as random under noise.
inline Vec3 nearest_normal(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals)
{
  const Vec3& ni = normals[i];
  if(is_zero(ni))
    return Vec3{};
  std::size_t nearest = i;
  double best = (std::numeric_limits<double>::max)();
  for(Index j : neighbors)
  {
    const double d = is_zero(normals[j]) ? best : squared_length(normals[j] - ni);
    const bool closer = d < best;
    best = closer ? d : best;
    nearest = closer ? j : nearest;
  }
  return normals[nearest];
}

// The angle between two unit vectors, clamped against rounding.
inline double angle_between_unit_vectors(const Vec3& a, const Vec3& b)
{
  return std::acos((std::max)(-1.0, (std::min)(1.0, dot(a, b))));
}

// eq. 1: the angle median n_AMED over the window {T} U N(T), the member whose sum of
// angles to all members is least (ties: the earliest, T first). `window` is scratch.
inline Vec3 angle_median_normal(std::size_t i, Index_row neighbors,
                                const std::vector<Vec3>& normals, std::vector<Index>& window,
                                std::vector<double>& angle_sums)
{
  if(is_zero(normals[i]))
    return Vec3{};
  window.assign(1, Index(i));
  for(Index j : neighbors)
    if(!is_zero(normals[j]))
      window.push_back(j);
  angle_sums.assign(window.size(), 0.0);
  for(std::size_t a = 0; a < window.size(); ++a)
    for(std::size_t b = a + 1; b < window.size(); ++b)
    {
      const double angle = angle_between_unit_vectors(normals[window[a]], normals[window[b]]);
      angle_sums[a] += angle;
      angle_sums[b] += angle;
    }
  const std::size_t best = std::size_t(std::min_element(angle_sums.begin(), angle_sums.end()) - angle_sums.begin());
  return normals[window[best]];
}

// eq. 7 from the n distances d_j of eq. 8 in `distances`: their mean squared deviation
// from their median n_MED (for an even count, the lower of the two middle values,
// x_((N+1)/2)); zero for no distance. Sorts the distances (up to max_network_input;
// beyond, moves the median to its place), and sums in that order.
inline double median_deviation(double* distances, std::size_t n)
{
  if(n == 0)
    return 0.0;
  if(n <= max_network_input) // the usual case
    sort_by_network(distances, n);
  else
    std::nth_element(distances, distances + (n - 1) / 2, distances + n);
  const double median = distances[(n - 1) / 2];
  double sum = 0.0;
  for(std::size_t k = 0; k < n; ++k)
    sum += (distances[k] - median) * (distances[k] - median);
  return sum / double(n);
}


// Room for the distances of a neighbourhood: on the stack up to the networks' size (the
// usual case), in `overflow` beyond.
inline double* distance_buffer(std::size_t count, double (&local)[max_network_input],
                               std::vector<double>& overflow)
{
  if(count <= max_network_input)
    return local;
  overflow.resize(count);
  return overflow.data();
}

// eqs. 7-8: the feature measure s_i, the mean squared deviation of the normal
// distances d_j = ||n_i - n_j||, j in N(T) \ {T}, from their median. Zero when T has
// no usable neighbour. `overflow` is scratch for neighbourhoods of more than
// max_network_input faces.
inline double feature_measure(std::size_t i, Index_row neighbors,
                              const std::vector<Vec3>& normals, std::vector<double>& overflow)
{
  const Vec3& ni = normals[i];
  if(is_zero(ni))
    return 0.0;
  double local[max_network_input];
  double* distances = distance_buffer(neighbors.size(), local, overflow);
  std::size_t n = 0;
  for(Index j : neighbors)
    if(!is_zero(normals[j]))
      distances[n++] = length(ni - normals[j]);
  return median_deviation(distances, n);
}

// The near mean (doc/algorithm.md, "The near mean"): of the n usable neighbours of T, those
// whose normal distance d_j = ||n_i - n_j|| is at most the distance of rank (n - 1) / 3
// (counting from 0 in increasing order), the nearest third, and T itself. This is that rank.
inline std::size_t near_mean_rank(std::size_t n) { return (n - 1) / 3; }

// The distance of rank near_mean_rank(n) among the n distances of median_deviation(),
// which has sorted them (up to max_network_input) or moved only their median into place.
inline double near_mean_cut(double* distances, std::size_t n)
{
  const std::size_t k = near_mean_rank(n);
  if(n > max_network_input)
    std::nth_element(distances, distances + k, distances + n);
  return distances[k];
}

// The near mean of face i: the area-weighted mean of n(T) and of the normals of the
// usable neighbours with ||n_i - n_j|| <= `cut`, normalised; zero when it (nearly)
// vanishes. Sums in row order, T first.
inline Vec3 near_mean_normal(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                             const std::vector<double>& areas, double cut)
{
  const Vec3& ni = normals[i];
  Vec3 sum = areas[i] * ni;
  double total_area = areas[i];
  for(Index j : neighbors)
  {
    const Vec3& nj = normals[j];
    if(is_zero(nj) || !(std::sqrt(squared_length(ni - nj)) <= cut))
      continue;
    sum += areas[j] * nj;
    total_area += areas[j];
  }
  return normalized_or_zero(sum, min_normal_length * total_area);
}

// What the feature-weighted filter needs of face i, from one walk over N(T): the mean
// m (eqs. 2-3), the feature side of the blend of eq. 10 and the feature measure s (eqs.
// 7-8), each bit for bit what mean_normal(), nearest_normal() (or near_mean_normal())
// and feature_measure() give (a degenerate neighbour has a zero area and normal:
// skipping it changes no sum).
struct Face_statistics
{
  Vec3 mean;
  Vec3 nearest; // eq. 9's nearest normal e(T); with the near mean, that mean (e(T) if it vanishes)
  double measure = 0;
  bool folded = false;       // is_folded_against(): fold untangling, step 1
  bool across_sheet = false; // spans_a_thin_sheet(), when asked: the residual correlation leaves it out
};

// Which normal the feature side of eq. 10 takes.
enum class Feature_side
{
  NEAREST_NORMAL, // eq. 9, as in the paper
  NEAR_MEAN       // near_mean_normal()
};

// The guidance normals a feature-weighted pass blends into the feature side of eq. 10 at
// high noise (doc/algorithm.md, "Guidance normals at high noise"): none while `normals`
// is null.
struct Guidance_blend
{
  const std::vector<Vec3>* normals = nullptr; // by face (guidance_normal())
  double share = 0;                           // the guidance normal's weight in the blend, in (0, 1]
};

// The feature side `side` of a face blended with its guidance normal `g`:
// (1 - share) side + share g, normalised; g where that vanishes, `side` where g is zero.
inline Vec3 guided_feature_side(const Vec3& side, const Vec3& g, double share)
{
  if(is_zero(g))
    return side;
  const Vec3 blend = normalized_or_zero((1.0 - share) * side + share * g, min_normal_length);
  return is_zero(blend) ? g : blend;
}

// Fold untangling, step 1 (doc/algorithm.md, "Fold untangling"): face T, of normal `n`
// and area `area`, is folded when its normal points away from the area-weighted sum of
// the normals of its neighbourhood N(T): n . sum_{U in N(T)} A(U) n(U) < 0, tested on
// `sum` = A(T) n + sum_{U in N(T)} A(U) n(U), the unnormalised mean of eqs. 2-3 that the
// feature-weighted pass sums anyway, as n . sum < A(T) |n|^2. A zero normal is not folded.
inline bool is_folded_against(const Vec3& n, double area, const Vec3& sum)
{
  return dot(n, sum) < area * dot(n, n);
}

// Two normals of a neighbourhood more than about 134 degrees apart (a dot product below
// this) are taken for the two sides of a part thinner than the neighbourhood
// (doc/algorithm.md, "Thin sheets in the residual correlation").
constexpr double thin_sheet_dot = -0.7;

// Two normals with a dot product below thin_sheet_dot are more than 134.4 degrees apart,
// so the farthest of them from a third is more than 67.2 degrees from it, at a distance
// above 2 sin(33.6 degrees) = 1.107: a neighbourhood whose normals all lie within this
// distance of T's spans no sheet, and the test is skipped (the same flags).
constexpr double thin_sheet_least_farthest_distance = 1.09;

// Whether the neighbourhood N(T) of face T spans a thin sheet: the usable normal of N(T)
// farthest from T's own (the first of the largest `distances`, eq. 8's, which are those
// of the `usable` neighbours in row order) and another usable normal of N(T) have a dot
// product below thin_sheet_dot (the pairs with the farthest one only: a face beside a
// sheet's rim has the other side's faces for its farthest, a face across the rim one
// side's, and either meets the other side's).
inline bool spans_a_thin_sheet(Index_row neighbors, const std::vector<Vec3>& normals, const double* distances,
                               std::size_t usable)
{
  const double* largest = std::max_element(distances, distances + usable); // the first of the largest
  if(usable == 0 || !(*largest > thin_sheet_least_farthest_distance))
    return false;
  Vec3 farthest;
  std::size_t rank = std::size_t(largest - distances); // among the usable neighbours
  for(Index j : neighbors)
    if(!is_zero(normals[j]) && rank-- == 0)
    {
      farthest = normals[j];
      break;
    }
  bool spans = false;
  for(Index j : neighbors)
    spans = spans || (!is_zero(normals[j]) && dot(farthest, normals[j]) < thin_sheet_dot);
  return spans;
}

inline Face_statistics face_statistics(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                                       const std::vector<double>& areas, std::vector<double>& overflow,
                                       Feature_side side = Feature_side::NEAREST_NORMAL, bool thin_sheets = false,
                                       Guidance_blend guidance = {})
{
  const Vec3& ni = normals[i];
  Face_statistics result;
  if(is_zero(ni))
    return result;
  double local[max_network_input];
  double* distances = distance_buffer(neighbors.size(), local, overflow);
  Vec3 sum = areas[i] * ni;
  double total_area = areas[i];
  double best = (std::numeric_limits<double>::max)();
  std::size_t nearest = i, n = 0;
  for(Index j : neighbors)
  {
    const Vec3& nj = normals[j];
    if(is_zero(nj))
      continue;
    sum += areas[j] * nj;
    total_area += areas[j];
    const double d = squared_length(ni - nj);
    const bool closer = d < best; // without a branch, as in nearest_normal()
    best = closer ? d : best;
    nearest = closer ? j : nearest;
    distances[n++] = d;
  }
  for(std::size_t k = 0; k < n; ++k) // apart, so that the square roots vectorise
    distances[k] = std::sqrt(distances[k]);
  // before the median sorts the distances
  result.across_sheet = thin_sheets && spans_a_thin_sheet(neighbors, normals, distances, n);
  const Vec3 m = normalized_or_zero(sum, min_normal_length * total_area);
  result.mean = is_zero(m) ? ni : m;
  result.nearest = normals[nearest];
  result.measure = median_deviation(distances, n);
  if(side == Feature_side::NEAR_MEAN && n > 0)
  {
    const Vec3 near = near_mean_normal(i, neighbors, normals, areas, near_mean_cut(distances, n));
    result.nearest = is_zero(near) ? result.nearest : near;
  }
  if(guidance.normals)
    result.nearest = guided_feature_side(result.nearest, (*guidance.normals)[i], guidance.share);
  result.folded = is_folded_against(ni, areas[i], sum);
  return result;
}

// The exponent -d2 / (2 sigma^2) of a Gaussian weight of the squared distance d2; with
// sigma = 0 the weight is 1 at d2 = 0 and 0 elsewhere (never 0 / 0).
inline double gaussian_exponent(double d2, double sigma)
{
  if(d2 == 0.0)
    return 0.0;
  if(!(sigma > 0.0))
    return -std::numeric_limits<double>::infinity();
  return -d2 / (2.0 * sigma * sigma);
}

// eq. 11: W(s) = exp(-s^2 / (2 sigma^2)); with sigma = 0, 1 for s = 0 and 0 otherwise.
inline double feature_weight(double s, double sigma) { return std::exp(gaussian_exponent(s * s, sigma)); }

// eq. 10: W(s) m + (1 - W(s)) e, normalised; e when the blend (nearly) vanishes.
inline Vec3 feature_weighted_normal(const Vec3& mean, const Vec3& nearest, double s, double sigma)
{
  const double w = feature_weight(s, sigma);
  const Vec3 blend = normalized_or_zero(w * mean + (1.0 - w) * nearest, min_normal_length);
  return is_zero(blend) ? nearest : blend;
}

// What one feature-weighted pass gives face i: its filtered normal (eqs. 10-11, the
// feature side by `side`), its feature measure s (eq. 8), its fold flag and, with
// `thin_sheets`, its thin-sheet flag (spans_a_thin_sheet()).
struct Filtered_face
{
  Vec3 target;
  double measure = 0;
  bool folded = false;
  bool across_sheet = false;
};

inline Filtered_face filtered_face(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                                   const std::vector<double>& areas, std::vector<double>& overflow, Feature_side side,
                                   double sigma, bool thin_sheets = false, Guidance_blend guidance = {})
{
  const Face_statistics statistics =
    face_statistics(i, neighbors, normals, areas, overflow, side, thin_sheets, guidance);
  return {feature_weighted_normal(statistics.mean, statistics.nearest, statistics.measure, sigma),
          statistics.measure, statistics.folded, statistics.across_sheet};
}

// The joint bilateral normal of T: the normals of T and N(T), weighted by area, by a
// Gaussian of the distance between centroids (sigma_spatial) and by a Gaussian of the
// distance between the range keys of T and of the neighbour (sigma_range), normalised;
// n(T) itself when the sum (nearly) vanishes. Degenerate faces take no part.
inline Vec3 joint_bilateral_normal(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                                   const std::vector<double>& areas, const std::vector<Vec3>& centroids,
                                   const std::vector<Vec3>& range_keys, double sigma_spatial, double sigma_range)
{
  const Vec3& ni = normals[i];
  if(is_zero(ni))
    return Vec3{};
  Vec3 sum = areas[i] * ni;
  double total_area = areas[i];
  for(Index j : neighbors)
  {
    const Vec3& nj = normals[j];
    if(is_zero(nj))
      continue;
    const double w = std::exp(gaussian_exponent(squared_length(centroids[j] - centroids[i]), sigma_spatial) +
                              gaussian_exponent(squared_length(range_keys[j] - range_keys[i]), sigma_range));
    sum += (areas[j] * w) * nj;
    total_area += areas[j];
  }
  const Vec3 b = normalized_or_zero(sum, min_normal_length * total_area);
  return is_zero(b) ? ni : b;
}

// Zheng et al. 2011, "Bilateral normal filtering for mesh denoising", eq. 6 (the local
// scheme): the joint bilateral normal with the normals themselves as range keys. A
// neighbour across a sharp edge differs in normal by far more than sigma_range and so
// weighs (nearly) nothing; on a smooth patch this is the mean.
inline Vec3 bilateral_normal(std::size_t i, Index_row neighbors, const std::vector<Vec3>& normals,
                             const std::vector<double>& areas, const std::vector<Vec3>& centroids,
                             double sigma_spatial, double sigma_range)
{
  return joint_bilateral_normal(i, neighbors, normals, areas, centroids, normals, sigma_spatial, sigma_range);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

CGAL_FPS_END_UNFUSED_ARITHMETIC

#endif
