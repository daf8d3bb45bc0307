// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_PARALLEL_FOR_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_PARALLEL_FOR_H

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#endif

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// Calls `chunk(begin, end)` over disjoint sub-ranges covering [0, n), none shorter than
// `grain` unless [0, n) is: in parallel with TBB for `Parallel_tag`, as one call
// otherwise. Every caller writes only the elements of its own sub-range, so the result
// does not depend on the split.
template <typename ConcurrencyTag, typename Chunk>
void parallel_for(std::size_t n, const Chunk& chunk, std::size_t grain = 1024)
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { chunk(r.begin(), r.end()); });
    return;
  }
#endif
  chunk(std::size_t(0), n);
}

// `block_value(begin, end)` of every fixed block of `fixed_block_size` indices of [0, n)
// (the last one shorter), in block order, computed in parallel with TBB for
// `Parallel_tag` a block at a time: a reduction over them in that order does not depend
// on the threads.
constexpr std::size_t fixed_block_size = 4096;

template <typename ConcurrencyTag, typename Value, typename BlockValue>
std::vector<Value> values_of_fixed_blocks(std::size_t n, const BlockValue& block_value)
{
  const std::size_t blocks = (n + fixed_block_size - 1) / fixed_block_size;
  std::vector<Value> values(blocks);
  parallel_for<ConcurrencyTag>(
    blocks,
    [&](std::size_t first, std::size_t last) {
      for(std::size_t b = first; b < last; ++b)
        values[b] = block_value(b * fixed_block_size, (std::min)(n, (b + 1) * fixed_block_size));
    },
    1);
  return values;
}

// The sums over i in [0, n) of the N values `term(i)` (a std::array<double, N>), taken in
// fixed blocks (values_of_fixed_blocks()) that are added in block order: the result does
// not depend on the threads.
template <typename ConcurrencyTag, std::size_t N, typename Term>
std::array<double, N> block_sums(std::size_t n, const Term& term)
{
  const std::vector<std::array<double, N>> partial =
    values_of_fixed_blocks<ConcurrencyTag, std::array<double, N>>(n, [&](std::size_t first, std::size_t last) {
      std::array<double, N> sums{};
      for(std::size_t i = first; i < last; ++i)
      {
        const std::array<double, N> t = term(i);
        for(std::size_t k = 0; k < N; ++k)
          sums[k] += t[k];
      }
      return sums;
    });
  std::array<double, N> total{};
  for(const std::array<double, N>& sums : partial)
    for(std::size_t k = 0; k < N; ++k)
      total[k] += sums[k];
  return total;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
