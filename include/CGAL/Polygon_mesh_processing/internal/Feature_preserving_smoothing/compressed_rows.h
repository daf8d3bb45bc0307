// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

using Index = std::uint32_t;

// A contiguous, read-only view of the indices of one row.
struct Index_span
{
  const Index* first;
  const Index* last;
  const Index* begin() const { return first; }
  const Index* end() const { return last; }
  std::size_t size() const { return std::size_t(last - first); }
  bool empty() const { return first == last; }
};

// Rows of indices stored back to back (compressed sparse rows): row i is
// items[offsets[i] .. offsets[i + 1]). Built once, read in every iteration. The offsets
// are `NarrowOffset`s while the items fit them (32-bit ones save 4 bytes per row, up to
// 4294967295 items: N(T) of about 350 million faces), std::size_t beyond.
template <typename NarrowOffset>
class Basic_compressed_rows
{
public:
  Basic_compressed_rows() : offsets_(1, 0) {}
  // the rows items[offsets[i] .. offsets[i + 1]); offsets starts at 0 and ends at items.size()
  Basic_compressed_rows(const std::vector<std::size_t>& offsets, std::vector<Index> items) : items_(std::move(items))
  {
    if(fits_narrow(items_.size()))
      offsets_.assign(offsets.begin(), offsets.end());
    else
      wide_offsets_ = offsets;
  }

  // appends a row made of [first, last)
  template <typename Iterator>
  void push_row(Iterator first, Iterator last)
  {
    items_.insert(items_.end(), first, last);
    if(wide_offsets_.empty() && !fits_narrow(items_.size()))
    {
      wide_offsets_.assign(offsets_.begin(), offsets_.end());
      std::vector<NarrowOffset>().swap(offsets_);
    }
    if(wide_offsets_.empty())
      offsets_.push_back(NarrowOffset(items_.size()));
    else
      wide_offsets_.push_back(items_.size());
  }

  std::size_t number_of_rows() const { return (wide_offsets_.empty() ? offsets_.size() : wide_offsets_.size()) - 1; }
  Index_span row(std::size_t i) const
  {
    if(wide_offsets_.empty())
      return {items_.data() + offsets_[i], items_.data() + offsets_[i + 1]};
    return {items_.data() + wide_offsets_[i], items_.data() + wide_offsets_[i + 1]};
  }
  // whether the offsets are std::size_t (more items than NarrowOffset counts)
  bool has_wide_offsets() const { return !wide_offsets_.empty(); }

private:
  static bool fits_narrow(std::size_t n) { return n <= std::size_t((std::numeric_limits<NarrowOffset>::max)()); }

  std::vector<NarrowOffset> offsets_;      // while the items fit them
  std::vector<std::size_t> wide_offsets_;  // else (offsets_ is then empty)
  std::vector<Index> items_;
};

using Compressed_rows = Basic_compressed_rows<std::uint32_t>;

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
