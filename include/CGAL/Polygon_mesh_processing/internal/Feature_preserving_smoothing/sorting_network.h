// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Branch-free sorting of a few doubles, for the median of eq. 8 over a neighbourhood of
// about 12 faces: Batcher's odd-even merge sort as a fixed list of compare-exchanges
// (min and max, no branch to mispredict). The network for n values is that of the next
// power of two cut down, at compile time, to the exchanges between positions below n:
// padding the input with +inf would leave the others without effect (every exchange
// puts its minimum at its lower position, so a +inf never moves below n). For 12 values
// this leaves 42 of the 63 exchanges. It is several times faster than std::nth_element,
// which was once the largest cost of an iteration (doc/performance.md, "Measurements
// behind the code"). The same networks sort several faces' distances side by side, one
// face per SIMD lane (face_statistics_block.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_SORTING_NETWORK_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_SORTING_NETWORK_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compiler_pragmas.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

// The largest count the networks sort; larger counts go to std::nth_element.
constexpr std::size_t max_network_input = 32;

struct Comparator
{
  unsigned char low = 0, high = 0; // after the exchange, v[low] <= v[high]
};

// Visits the compare-exchanges of Batcher's odd-even merge sort of N elements (N a
// power of two), in order.
template <typename Visit>
constexpr void for_each_batcher_comparator(std::size_t N, Visit visit)
{
  for(std::size_t p = 1; p < N; p <<= 1)
    for(std::size_t k = p; k >= 1; k >>= 1)
      for(std::size_t j = k % p; j + k < N; j += 2 * k)
        for(std::size_t i = 0; i < k && i + j + k < N; ++i)
          if((i + j) / (2 * p) == (i + j + k) / (2 * p))
            visit(i + j, i + j + k);
}

constexpr std::size_t next_power_of_two(std::size_t n)
{
  std::size_t p = 1;
  while(p < n)
    p <<= 1;
  return p;
}

// Batcher's network for next_power_of_two(n) elements, its exchanges between positions
// below n only: the network that sorts n values.
constexpr std::size_t max_batcher_comparators = 191; // for 32 elements
struct Comparator_list
{
  std::array<Comparator, max_batcher_comparators> items{};
  std::size_t size = 0;
};

constexpr Comparator_list sorting_network(std::size_t n)
{
  Comparator_list list;
  for_each_batcher_comparator(next_power_of_two(n), [&](std::size_t low, std::size_t high) {
    if(high < n)
    {
      list.items[list.size].low = static_cast<unsigned char>(low);
      list.items[list.size].high = static_cast<unsigned char>(high);
      ++list.size;
    }
  });
  return list;
}

// Sorts v[0 .. n-1] in increasing order; n between 1 and max_network_input. `Value` is
// double, or a SIMD vector of doubles (face_statistics_block.h), which this sorts lane
// by lane: `b < a` is then a mask, and `?:` selects lane by lane.
template <std::size_t n, typename Value>
void sort_by_network(Value* v)
{
  static constexpr Comparator_list network = sorting_network(n);
  CGAL_FPS_UNROLL_FULLY
  for(std::size_t c = 0; c < network.size; ++c)
  {
    const Value a = v[network.items[c].low], b = v[network.items[c].high];
    if constexpr(std::is_floating_point<Value>::value)
    {
      v[network.items[c].low] = (std::min)(a, b);
      v[network.items[c].high] = (std::max)(a, b);
    }
    else
    {
      const auto swap = b < a;
      v[network.items[c].low] = swap ? b : a;
      v[network.items[c].high] = swap ? a : b;
    }
  }
}

template <std::size_t... counts>
constexpr std::array<void (*)(double*), sizeof...(counts)> sorting_networks(std::index_sequence<counts...>)
{
  return {&sort_by_network<counts + 1, double>...};
}

// sort_by_network<n>(v) for a count known only at run time, 1 <= n <= max_network_input.
inline void sort_by_network(double* v, std::size_t n)
{
  static constexpr auto networks = sorting_networks(std::make_index_sequence<max_network_input>());
  networks[n - 1](v);
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
