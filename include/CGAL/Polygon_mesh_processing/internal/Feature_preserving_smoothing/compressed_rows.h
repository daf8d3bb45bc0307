// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H

#include <cstddef>
#include <cstdint>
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
// items[offsets[i] .. offsets[i + 1]). Built once, read in every iteration.
class Compressed_rows
{
public:
  Compressed_rows() : offsets_(1, 0) {}
  // the rows items[offsets[i] .. offsets[i + 1]); offsets starts at 0 and ends at items.size()
  Compressed_rows(std::vector<std::size_t> offsets, std::vector<Index> items)
    : offsets_(std::move(offsets)), items_(std::move(items))
  {}

  // appends a row made of [first, last)
  template <typename Iterator>
  void push_row(Iterator first, Iterator last)
  {
    items_.insert(items_.end(), first, last);
    offsets_.push_back(items_.size());
  }

  std::size_t number_of_rows() const { return offsets_.size() - 1; }
  Index_span row(std::size_t i) const
  {
    return {items_.data() + offsets_[i], items_.data() + offsets_[i + 1]};
  }

private:
  std::vector<std::size_t> offsets_;
  std::vector<Index> items_;
};

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
