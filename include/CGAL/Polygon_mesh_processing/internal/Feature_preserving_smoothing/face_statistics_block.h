// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// filtered_face() for `statistics_lanes` consecutive faces at once, one face per SIMD
// lane (GCC's and Clang's vector extensions, on a target with AVX or AVX-512): the walk
// over N(T) of eqs. 2-3, 9 and 8, the square roots, the sorting network of eq. 7, the
// deviation sum, the normalisations and the blend of eq. 10, with no dependence between
// lanes. The loads of the neighbours' normals and areas, the lookup of e(T) and eq.
// 11's exp stay scalar, lane by lane.
//
// With the near mean (Feature_side::NEAR_MEAN), a second loop over the slots sums the
// neighbours the walk gathered within each lane's cut.
//
// Every lane performs the operations of filtered_face() in the same order on the same
// values, so the results are the same bit for bit (tested): where a face skips a
// degenerate neighbour, a lane keeps its sums by a select instead of adding zero, and
// pads its distances with +inf, which sort after every distance and are not summed.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_STATISTICS_BLOCK_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_FACE_STATISTICS_BLOCK_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compiler_pragmas.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/normal_filters.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/sorting_network.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#if defined(__GNUC__) && defined(__AVX__)
#define CGAL_FPS_HAS_BLOCK_STATISTICS 1
#include <immintrin.h>
#endif

CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// Faces per block: as many doubles as one SIMD register of the target holds. Without
// AVX, one face at a time: blocks of two faces in SSE2 registers are slower than
// face_statistics(), whose selects cost three instructions each there
// (doc/performance.md, "Measurements behind the code").
#if defined(__AVX512F__)
constexpr std::size_t statistics_lanes = 8;
#elif defined(__AVX__)
constexpr std::size_t statistics_lanes = 4;
#else
constexpr std::size_t statistics_lanes = 1;
#endif

#if defined(CGAL_FPS_HAS_BLOCK_STATISTICS) // GCC's and Clang's vector extensions
// these functions are inline, and their vectors never cross a library's interface
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// One double per lane; the compiler maps it onto the SIMD registers of its target.
typedef double Block __attribute__((vector_size(statistics_lanes * sizeof(double))));
typedef std::int64_t Block_mask __attribute__((vector_size(statistics_lanes * sizeof(double))));

inline Block broadcast(double x) { return Block{} + x; }

// sqrt lane by lane, rounded as std::sqrt rounds (IEEE 754 requires it). Spelled with
// the target's SIMD square root: a loop of std::sqrt, which may set errno, is not
// vectorised.
inline Block square_root(Block v)
{
#if defined(__AVX512F__)
  // the masked form: the plain one starts from an undefined register, which GCC 12 warns of
  return _mm512_maskz_sqrt_pd(__mmask8(0xff), v);
#else
  return _mm256_sqrt_pd(v);
#endif
}

// The k-th neighbour of every lane, gathered: its normal, its area, and
// whether it is usable (in the row, and not degenerate: is_zero() lane by lane).
struct Gathered_neighbor
{
  Block x, y, z, area;
  Block_mask usable;
};

// The face numbers of the k-th neighbours, lane by lane (the face itself past the end of
// its row).
struct Lane_indices
{
  Index face[statistics_lanes];
};

// The k-th neighbours' normals and areas, loaded lane by lane: on AMD Zen 4 a whole run
// is 7% faster than with the hardware gather instructions (doc/performance.md, "What
// was changed, measured").
inline Gathered_neighbor gather_neighbor(const Lane_indices& j, Block usable_slot,
                                         const std::vector<Vec3>& normals, const std::vector<double>& areas)
{
  Gathered_neighbor g;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    const Vec3& n = normals[j.face[l]];
    g.x[l] = n.x, g.y[l] = n.y, g.z[l] = n.z;
    g.area[l] = areas[j.face[l]];
  }
  const Block zero{};
  g.usable = (usable_slot != zero) & ((g.x != zero) | (g.y != zero) | (g.z != zero));
  return g;
}

// What the walk over N(T) accumulates, lane by lane.
template <std::size_t width>
struct Lane_sums
{
  Block sx, sy, sz, total_area; // eqs. 2-3
  Block best, nearest_slot;     // eq. 9: the least squared distance so far, at which slot (-1: T)
  Block count;                  // usable neighbours
  Block distance[width];        // eq. 8, +inf past the usable ones (sorted by median_deviations())
  Block slot_distance[width];   // the same, slot by slot, for the near mean (+inf: unusable)
  Block slot_x[width], slot_y[width], slot_z[width], slot_area[width]; // each slot's neighbours, likewise
};

// The faces of one block, lane by lane: their rows, their own normals and areas.
struct Block_faces
{
  Index_row rows[statistics_lanes];
  Block nx, ny, nz, area, row_sizes;
  std::size_t longest = 0; // the longest row
};

inline Block_faces load_block(std::size_t first, const Compressed_rows& neighbors, const std::vector<Vec3>& normals,
                              const std::vector<double>& areas)
{
  Block_faces b;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    b.rows[l] = neighbors.row(first + l);
    b.longest = (std::max)(b.longest, b.rows[l].size());
    b.row_sizes[l] = double(b.rows[l].size());
    const Vec3& ni = normals[first + l];
    b.nx[l] = ni.x, b.ny[l] = ni.y, b.nz[l] = ni.z;
    b.area[l] = areas[first + l];
  }
  return b;
}

// The neighbours of the block slot by slot: slot k holds the k-th neighbour of every lane,
// or the lane's own face past the end of its row. Each row is decoded once, in one loop.
inline void lane_indices_by_slot(std::size_t first, const Block_faces& b, Lane_indices* slots)
{
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    const Index_row& row = b.rows[l];
    for(std::size_t k = 0; k < row.size(); ++k)
      slots[k].face[l] = row[k];
    for(std::size_t k = row.size(); k < b.longest; ++k)
      slots[k].face[l] = Index(first + l);
  }
}

// Step 1, gather and sum: the walk over N(T) of every lane, neighbour k of all lanes at
// once (a lane past the end of its row gathers its own face, unusable): the sums of
// eqs. 2-3, the nearest normal of eq. 9 and the distances of eq. 8.
template <std::size_t width>
Lane_sums<width> walk_neighborhoods(std::size_t first, const Block_faces& b, const std::vector<Vec3>& normals,
                                    const std::vector<double>& areas)
{
  Lane_indices slots[width];
  lane_indices_by_slot(first, b, slots);
  const Block infinity = broadcast(std::numeric_limits<double>::infinity());
  Lane_sums<width> sums;
  sums.sx = b.area * b.nx, sums.sy = b.area * b.ny, sums.sz = b.area * b.nz;
  sums.total_area = b.area;
  sums.best = broadcast((std::numeric_limits<double>::max)());
  sums.nearest_slot = broadcast(-1.0);
  sums.count = Block{};
  for(std::size_t k = 0; k < b.longest; ++k)
  {
    const Block in_row = broadcast(double(k)) < b.row_sizes ? broadcast(1.0) : Block{};
    const Gathered_neighbor g = gather_neighbor(slots[k], in_row, normals, areas);
    sums.sx = g.usable ? sums.sx + g.area * g.x : sums.sx;
    sums.sy = g.usable ? sums.sy + g.area * g.y : sums.sy;
    sums.sz = g.usable ? sums.sz + g.area * g.z : sums.sz;
    sums.total_area = g.usable ? sums.total_area + g.area : sums.total_area;
    const Block dx = b.nx - g.x, dy = b.ny - g.y, dz = b.nz - g.z;
    const Block d = dx * dx + dy * dy + dz * dz;
    const Block_mask closer = g.usable & (d < sums.best);
    sums.best = closer ? d : sums.best;
    sums.nearest_slot = closer ? broadcast(double(k)) : sums.nearest_slot;
    sums.distance[k] = g.usable ? square_root(d) : infinity;
    sums.slot_distance[k] = sums.distance[k];
    sums.slot_x[k] = g.x, sums.slot_y[k] = g.y, sums.slot_z[k] = g.z, sums.slot_area[k] = g.area;
    sums.count = g.usable ? sums.count + 1.0 : sums.count;
  }
  for(std::size_t k = b.longest; k < width; ++k)
    sums.distance[k] = infinity;
  return sums;
}

// Step 2, the median: eq. 8's mean squared deviation of the distances from their lower
// median (eq. 7), after sorting every lane's distances by the network.
template <std::size_t width>
Block median_deviations(Lane_sums<width>& sums, std::size_t longest)
{
  sort_by_network<width>(sums.distance); // lane by lane
  Block median;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    const std::size_t count = std::size_t(sums.count[l]);
    median[l] = sums.distance[count == 0 ? 0 : (count - 1) / 2][l];
  }
  Block deviation{};
  for(std::size_t k = 0; k < longest; ++k)
  {
    const Block e = sums.distance[k] - median;
    deviation = broadcast(double(k)) < sums.count ? deviation + e * e : deviation;
  }
  return deviation;
}

// The near mean's sums (near_mean_normal()), lane by lane: T and the usable neighbours
// within the distance of rank near_mean_rank() of their lane (after median_deviations()
// sorted the distances), in slot order; an unusable slot's distance is +inf, past every
// cut.
struct Near_sums
{
  Block sx, sy, sz, total_area;
};

template <std::size_t width>
Near_sums near_mean_sums(const Block_faces& b, const Lane_sums<width>& sums)
{
  Block cut;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    const std::size_t count = std::size_t(sums.count[l]);
    cut[l] = count == 0 ? -1.0 : sums.distance[near_mean_rank(count)][l];
  }
  Near_sums near;
  near.sx = b.area * b.nx, near.sy = b.area * b.ny, near.sz = b.area * b.nz;
  near.total_area = b.area;
  for(std::size_t k = 0; k < b.longest; ++k)
  {
    const Block_mask within = sums.slot_distance[k] <= cut;
    const Block area = sums.slot_area[k];
    near.sx = within ? near.sx + area * sums.slot_x[k] : near.sx;
    near.sy = within ? near.sy + area * sums.slot_y[k] : near.sy;
    near.sz = within ? near.sz + area * sums.slot_z[k] : near.sz;
    near.total_area = within ? near.total_area + area : near.total_area;
  }
  return near;
}

// spans_a_thin_sheet() lane by lane, from the slots the walk gathered: the normal of each
// lane's first slot of the largest distance against every usable slot's (an unusable
// slot's distance is +inf, past every usable one). A lane without a usable neighbour
// has no farthest slot and spans none. After median_deviations() sorted the distances,
// whose largest tells the blocks with no lane beyond thin_sheet_least_farthest_distance,
// which span none.
template <std::size_t width>
Block_mask spans_a_thin_sheet(const Lane_sums<width>& sums, std::size_t longest)
{
  bool any_far = false;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    const std::size_t count = std::size_t(sums.count[l]);
    any_far = any_far || (count > 0 && sums.distance[count - 1][l] > thin_sheet_least_farthest_distance);
  }
  if(!any_far)
    return Block{} != Block{};
  const Block infinity = broadcast(std::numeric_limits<double>::infinity());
  Block worst = broadcast(-1.0), fx{}, fy{}, fz{};
  for(std::size_t k = 0; k < longest; ++k)
  {
    const Block_mask farther = (sums.slot_distance[k] != infinity) & (sums.slot_distance[k] > worst);
    worst = farther ? sums.slot_distance[k] : worst;
    fx = farther ? sums.slot_x[k] : fx, fy = farther ? sums.slot_y[k] : fy, fz = farther ? sums.slot_z[k] : fz;
  }
  Block_mask spans = Block{} != Block{};
  for(std::size_t k = 0; k < longest; ++k)
  {
    const Block d = fx * sums.slot_x[k] + fy * sums.slot_y[k] + fz * sums.slot_z[k];
    spans = spans | ((sums.slot_distance[k] != infinity) & (d < broadcast(thin_sheet_dot)));
  }
  return spans;
}

// Three doubles per lane: a normal, or a sum of normals, of every face of the block.
struct Lane_vectors
{
  Block x, y, z;
};

inline Block_mask is_zero(const Lane_vectors& v)
{
  const Block zero{};
  return (v.x == zero) & (v.y == zero) & (v.z == zero);
}

inline Lane_vectors select(Block_mask where, const Lane_vectors& a, const Lane_vectors& b)
{
  return {where ? a.x : b.x, where ? a.y : b.y, where ? a.z : b.z};
}

// normalized_or_zero() lane by lane, the same bit for bit.
inline Lane_vectors normalized_or_zero(const Lane_vectors& v, Block min_length)
{
  const Block l = square_root(v.x * v.x + v.y * v.y + v.z * v.z);
  const Block_mask usable = l > min_length;
  const Block inverse = broadcast(1.0) / (usable ? l : broadcast(1.0));
  return select(usable, Lane_vectors{inverse * v.x, inverse * v.y, inverse * v.z}, Lane_vectors{});
}

// Step 3, the feature side of eq. 10 of every lane: e(T) by its slot, or, from `near`
// when not null, the near mean where the lane has a usable neighbour and the mean does
// not vanish; then, with `guidance`, blended with each face's guidance normal
// (guided_feature_side()). e(T) is looked up only in the lanes that take it.
template <std::size_t width>
Lane_vectors feature_side_normals(std::size_t first, const Block_faces& b, const Lane_sums<width>& sums,
                                  const Near_sums* near, const std::vector<Vec3>& normals,
                                  Guidance_blend guidance = {})
{
  Lane_vectors side{};
  Block_mask takes_nearest = Block{} == Block{};
  if(near)
  {
    side = normalized_or_zero(Lane_vectors{near->sx, near->sy, near->sz}, broadcast(min_normal_length) * near->total_area);
    takes_nearest = is_zero(side) | (sums.count == Block{});
  }
  for(std::size_t l = 0; l < statistics_lanes; ++l)
    if(takes_nearest[l])
    {
      const double slot = sums.nearest_slot[l];
      const Vec3& e = slot < 0 ? normals[first + l] : normals[b.rows[l][std::size_t(slot)]];
      side.x[l] = e.x, side.y[l] = e.y, side.z[l] = e.z;
    }
  if(guidance.normals)
    for(std::size_t l = 0; l < statistics_lanes; ++l)
    {
      const Vec3 g = guided_feature_side(Vec3{side.x[l], side.y[l], side.z[l]}, (*guidance.normals)[first + l],
                                         guidance.share);
      side.x[l] = g.x, side.y[l] = g.y, side.z[l] = g.z;
    }
  return side;
}

// Step 4, the blend: filtered_face() of every lane, from m(T) (eqs. 2-3), the feature
// side, s(T) (eq. 8), the fold flag and the thin-sheet flag `sheet`, with eq. 11's
// weight by std::exp lane by lane; a degenerate face gets a zero target, a zero measure
// and no flag.
template <std::size_t width>
void write_filtered_faces(const Block_faces& b, const Lane_sums<width>& sums, Block deviation,
                          const Lane_vectors& side, double sigma, Block_mask sheet, Filtered_face* out)
{
  const Block zero{}, one = broadcast(1.0);
  const Lane_vectors n{b.nx, b.ny, b.nz};
  const Block_mask degenerate = is_zero(n);
  const Lane_vectors sum{sums.sx, sums.sy, sums.sz};
  const Lane_vectors m = normalized_or_zero(sum, broadcast(min_normal_length) * sums.total_area);
  const Lane_vectors mean = select(is_zero(m), n, m);
  const Block_mask no_neighbor = sums.count == zero;
  const Block measure = no_neighbor ? zero : deviation / (no_neighbor ? one : sums.count);
  const Block_mask folded = (n.x * sum.x + n.y * sum.y + n.z * sum.z) < b.area * (n.x * n.x + n.y * n.y + n.z * n.z);
  Block w;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
    w[l] = feature_weight(measure[l], sigma);
  const Block rest = one - w;
  const Lane_vectors blend = normalized_or_zero(
    Lane_vectors{w * mean.x + rest * side.x, w * mean.y + rest * side.y, w * mean.z + rest * side.z},
    broadcast(min_normal_length));
  const Lane_vectors target = select(degenerate, Lane_vectors{}, select(is_zero(blend), side, blend));
  for(std::size_t l = 0; l < statistics_lanes; ++l)
  {
    out[l].target = Vec3{target.x[l], target.y[l], target.z[l]};
    out[l].measure = degenerate[l] ? 0.0 : measure[l];
    out[l].folded = !degenerate[l] && folded[l];
    out[l].across_sheet = !degenerate[l] && sheet[l];
  }
}

template <std::size_t width>
void filtered_block(std::size_t first, const Compressed_rows& neighbors, const std::vector<Vec3>& normals,
                    const std::vector<double>& areas, Feature_side side, double sigma, bool thin_sheets,
                    Guidance_blend guidance, Filtered_face* out)
{
  const Block_faces b = load_block(first, neighbors, normals, areas);
  Lane_sums<width> sums = walk_neighborhoods<width>(first, b, normals, areas);
  const Block deviation = median_deviations(sums, b.longest);
  const Block_mask sheet = thin_sheets ? spans_a_thin_sheet(sums, b.longest) : Block{} != Block{};
  if(side == Feature_side::NEAR_MEAN)
  {
    const Near_sums near = near_mean_sums(b, sums);
    write_filtered_faces(b, sums, deviation, feature_side_normals(first, b, sums, &near, normals, guidance), sigma,
                         sheet, out);
  }
  else
    write_filtered_faces(b, sums, deviation, feature_side_normals(first, b, sums, nullptr, normals, guidance), sigma,
                         sheet, out);
}

#pragma GCC diagnostic pop
#endif // CGAL_FPS_HAS_BLOCK_STATISTICS

// filtered_face() of faces first .. first + statistics_lanes - 1 with `sigma` (and
// `thin_sheets`, `guidance`), the same bit for bit, into out[0 .. statistics_lanes - 1]. A
// neighbourhood of more than max_network_input faces sends the block through
// filtered_face(), with `overflow` as its scratch.
inline void filtered_faces_block(std::size_t first, const Compressed_rows& neighbors, const std::vector<Vec3>& normals,
                                 const std::vector<double>& areas, std::vector<double>& overflow, Feature_side side,
                                 double sigma, Filtered_face* out, bool thin_sheets = false,
                                 Guidance_blend guidance = {})
{
#if defined(CGAL_FPS_HAS_BLOCK_STATISTICS)
  std::size_t longest = 0;
  for(std::size_t l = 0; l < statistics_lanes; ++l)
    longest = (std::max)(longest, neighbors.row(first + l).size());
  if(longest <= 16)
    return filtered_block<16>(first, neighbors, normals, areas, side, sigma, thin_sheets, guidance, out);
  if(longest <= max_network_input)
    return filtered_block<max_network_input>(first, neighbors, normals, areas, side, sigma, thin_sheets, guidance,
                                             out);
#endif
  for(std::size_t l = 0; l < statistics_lanes; ++l)
    out[l] =
      filtered_face(first + l, neighbors.row(first + l), normals, areas, overflow, side, sigma, thin_sheets, guidance);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

CGAL_FPS_END_UNFUSED_ARITHMETIC

#endif
