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

// Calls `chunk(begin, end)` over disjoint sub-ranges covering [0, n): in parallel with
// TBB for `Parallel_tag`, as one call otherwise. Every caller writes only the elements
// of its own sub-range, so the result does not depend on the split.
template <typename ConcurrencyTag, typename Chunk>
void parallel_for(std::size_t n, const Chunk& chunk)
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) { chunk(r.begin(), r.end()); });
    return;
  }
#endif
  chunk(std::size_t(0), n);
}

// The largest of `chunk_max(begin, end)` over disjoint sub-ranges covering [0, n), and
// `lowest` for n = 0: in parallel with TBB for `Parallel_tag`, as one call otherwise.
// A maximum does not depend on the order it is taken in, so neither does the result.
template <typename ConcurrencyTag, typename ChunkMax>
double parallel_max(std::size_t n, double lowest, const ChunkMax& chunk_max)
{
  if(n == 0)
    return lowest;
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
    return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1024), lowest,
      [&](const tbb::blocked_range<std::size_t>& r, double so_far) {
        return (std::max)(so_far, chunk_max(r.begin(), r.end()));
      },
      [](double a, double b) { return (std::max)(a, b); });
#endif
  return (std::max)(lowest, chunk_max(std::size_t(0), n));
}

// The sums over i in [0, n) of the N values `term(i)` (a std::array<double, N>), taken in
// fixed blocks of 4096 indices that are added in block order, in parallel with TBB for
// `Parallel_tag`: the result does not depend on the threads.
template <typename ConcurrencyTag, std::size_t N, typename Term>
std::array<double, N> block_sums(std::size_t n, const Term& term)
{
  constexpr std::size_t block = 4096;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::array<double, N>> partial(blocks);
  parallel_for<ConcurrencyTag>(blocks, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
    {
      std::array<double, N> sums{};
      for(std::size_t i = b * block; i < (std::min)(n, (b + 1) * block); ++i)
      {
        const std::array<double, N> t = term(i);
        for(std::size_t k = 0; k < N; ++k)
          sums[k] += t[k];
      }
      partial[b] = sums;
    }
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
