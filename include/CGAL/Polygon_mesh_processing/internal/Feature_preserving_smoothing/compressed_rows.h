// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPRESSED_ROWS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

using Index = std::uint32_t;

// A read-only, random-access view of the indices of one row: either 16-bit differences
// from a base (a narrow row) or 32-bit indices (a wide row).
class Index_row
{
public:
  class iterator;

  Index_row() = default;
  // the 32-bit indices [first, last)
  Index_row(const Index* first, const Index* last) : wide_(first), size_(std::size_t(last - first)) {}
  // base + differences[k] for k < size
  Index_row(const std::uint16_t* differences, Index base, std::size_t size)
    : narrow_(differences), base_(base), size_(size)
  {}

  Index operator[](std::size_t k) const { return wide_ ? wide_[k] : Index(base_ + narrow_[k]); }
  iterator begin() const;
  iterator end() const;
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

private:
  const std::uint16_t* narrow_ = nullptr;
  const Index* wide_ = nullptr;
  Index base_ = 0;
  std::size_t size_ = 0;
};

class Index_row::iterator
{
public:
  using iterator_category = std::random_access_iterator_tag;
  using value_type = Index;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = Index;

  iterator() = default;
  iterator(const Index_row& row, std::size_t k) : row_(row), k_(k) {}
  Index operator*() const { return row_[k_]; }
  Index operator[](difference_type d) const { return row_[std::size_t(difference_type(k_) + d)]; }
  iterator& operator++() { return ++k_, *this; }
  iterator operator++(int) { iterator old = *this; ++k_; return old; }
  iterator& operator--() { return --k_, *this; }
  iterator operator--(int) { iterator old = *this; --k_; return old; }
  iterator& operator+=(difference_type d) { return k_ = std::size_t(difference_type(k_) + d), *this; }
  iterator& operator-=(difference_type d) { return *this += -d; }
  friend iterator operator+(iterator i, difference_type d) { return i += d; }
  friend iterator operator+(difference_type d, iterator i) { return i += d; }
  friend iterator operator-(iterator i, difference_type d) { return i -= d; }
  friend difference_type operator-(const iterator& a, const iterator& b)
  {
    return difference_type(a.k_) - difference_type(b.k_);
  }
  friend bool operator==(const iterator& a, const iterator& b) { return a.k_ == b.k_; }
  friend bool operator!=(const iterator& a, const iterator& b) { return a.k_ != b.k_; }
  friend bool operator<(const iterator& a, const iterator& b) { return a.k_ < b.k_; }
  friend bool operator>(const iterator& a, const iterator& b) { return a.k_ > b.k_; }
  friend bool operator<=(const iterator& a, const iterator& b) { return a.k_ <= b.k_; }
  friend bool operator>=(const iterator& a, const iterator& b) { return a.k_ >= b.k_; }

private:
  Index_row row_; // a copy: an iterator may outlive the view it came from
  std::size_t k_ = 0;
};

inline Index_row::iterator Index_row::begin() const { return iterator(*this, 0); }
inline Index_row::iterator Index_row::end() const { return iterator(*this, size_); }

// Rows of indices stored back to back (compressed sparse rows), built once and read in
// every iteration. A row whose indices span fewer than 65536 numbers (on the
// neighbourhoods of a mesh in locality order, about 98% of them) is stored as 16-bit
// differences from its least index, the base; any other row as 32-bit indices in a
// second store. Per row: a `NarrowOffset` into the 16-bit store while its items fit one
// (32-bit offsets save 4 bytes per row up to 4294967295 items), std::size_t beyond, and
// the 32-bit base, which for a wide row is its number among the wide rows instead.
template <typename NarrowOffset>
class Basic_compressed_rows
{
public:
  static constexpr std::size_t narrow_span = 65535; // the largest difference a narrow row holds

  // How many indices a row has, and its least and greatest.
  struct Row_extent
  {
    std::size_t size = 0;
    Index least = 0, greatest = 0;
  };

  // the extent of the row [first, last)
  template <typename Iterator>
  static Row_extent extent_of(Iterator first, Iterator last)
  {
    Row_extent e;
    e.size = std::size_t(std::distance(first, last));
    if(first != last)
    {
      const auto least_greatest = std::minmax_element(first, last);
      e.least = Index(*least_greatest.first), e.greatest = Index(*least_greatest.second);
    }
    return e;
  }

  Basic_compressed_rows() : offsets_(1, 0) {}
  // the rows items[offsets[i] .. offsets[i + 1]); offsets starts at 0 and ends at items.size()
  Basic_compressed_rows(const std::vector<std::size_t>& offsets, const std::vector<Index>& items)
  {
    std::vector<Row_extent> extents(offsets.size() - 1);
    for(std::size_t i = 0; i + 1 < offsets.size(); ++i)
      extents[i] = extent_of(items.data() + offsets[i], items.data() + offsets[i + 1]);
    lay_out(extents);
    for(std::size_t i = 0; i < extents.size(); ++i)
      fill_row(i, items.data() + offsets[i]);
  }

  // Rows of the given extents, to be filled by fill_row().
  explicit Basic_compressed_rows(const std::vector<Row_extent>& extents) { lay_out(extents); }

  // Writes row i, whose extent was given to the constructor, from `items`. Rows may be
  // filled in any order, and different rows at once.
  void fill_row(std::size_t i, const Index* items)
  {
    if(is_wide(i))
      std::copy(items, items + (wide_offsets_[bases_[i] + 1] - wide_offsets_[bases_[i]]),
                wide_items_.begin() + std::ptrdiff_t(wide_offsets_[bases_[i]]));
    else
    {
      const std::size_t first = narrow_offset(i), size = narrow_offset(i + 1) - first;
      for(std::size_t k = 0; k < size; ++k)
        narrow_items_[first + k] = std::uint16_t(items[k] - bases_[i]);
    }
  }

  // appends a row made of [first, last)
  template <typename Iterator>
  void push_row(Iterator first, Iterator last)
  {
    const Row_extent e = extent_of(first, last);
    if(needs_wide(e))
    {
      bases_.push_back(Index(number_of_wide_rows()));
      wide_items_.insert(wide_items_.end(), first, last);
      wide_offsets_.push_back(wide_items_.size());
    }
    else
    {
      bases_.push_back(base_of(e));
      for(Iterator j = first; j != last; ++j)
        narrow_items_.push_back(std::uint16_t(Index(*j) - e.least));
    }
    if(wide_narrow_offsets_.empty() && !fits_narrow(narrow_items_.size()))
    {
      wide_narrow_offsets_.assign(offsets_.begin(), offsets_.end());
      std::vector<NarrowOffset>().swap(offsets_);
    }
    if(wide_narrow_offsets_.empty())
      offsets_.push_back(NarrowOffset(narrow_items_.size()));
    else
      wide_narrow_offsets_.push_back(narrow_items_.size());
  }

  std::size_t number_of_rows() const { return bases_.size(); }
  Index_row row(std::size_t i) const
  {
    if(is_wide(i))
    {
      const Index* items = wide_items_.data();
      return {items + wide_offsets_[bases_[i]], items + wide_offsets_[bases_[i] + 1]};
    }
    const std::size_t first = narrow_offset(i);
    return {narrow_items_.data() + first, bases_[i], narrow_offset(i + 1) - first};
  }
  // whether the offsets into the 16-bit store are std::size_t (more items than NarrowOffset counts)
  bool has_wide_offsets() const { return !wide_narrow_offsets_.empty(); }
  // how many rows are stored as 32-bit indices
  std::size_t number_of_wide_rows() const { return wide_offsets_.size() - 1; }

private:
  static constexpr Index empty_row = (std::numeric_limits<Index>::max)(); // the base of an empty row

  static bool fits_narrow(std::size_t n) { return n <= std::size_t((std::numeric_limits<NarrowOffset>::max)()); }
  static bool needs_wide(const Row_extent& e) { return e.size > 0 && std::size_t(e.greatest - e.least) > narrow_span; }
  static Index base_of(const Row_extent& e) { return e.size > 0 ? e.least : empty_row; }

  std::size_t narrow_offset(std::size_t i) const
  {
    return wide_narrow_offsets_.empty() ? std::size_t(offsets_[i]) : wide_narrow_offsets_[i];
  }
  // a wide row has no 16-bit items and a base other than an empty row's
  bool is_wide(std::size_t i) const { return narrow_offset(i) == narrow_offset(i + 1) && bases_[i] != empty_row; }

  void lay_out(const std::vector<Row_extent>& extents)
  {
    std::vector<std::size_t> narrow(1, 0);
    narrow.reserve(extents.size() + 1);
    bases_.resize(extents.size());
    for(std::size_t i = 0; i < extents.size(); ++i)
    {
      const Row_extent& e = extents[i];
      const bool wide = needs_wide(e);
      if(wide)
      {
        bases_[i] = Index(number_of_wide_rows());
        wide_offsets_.push_back(wide_offsets_.back() + e.size);
      }
      else
        bases_[i] = base_of(e);
      narrow.push_back(narrow.back() + (wide ? 0 : e.size));
    }
    if(fits_narrow(narrow.back()))
      offsets_.assign(narrow.begin(), narrow.end());
    else
      wide_narrow_offsets_ = std::move(narrow);
    narrow_items_.resize(narrow_offset(extents.size()));
    wide_items_.resize(wide_offsets_.back());
  }

  std::vector<NarrowOffset> offsets_;              // into narrow_items_, while they fit
  std::vector<std::size_t> wide_narrow_offsets_;   // else (offsets_ is then empty)
  std::vector<Index> bases_;                       // per row: the least index, or the wide row's number
  std::vector<std::uint16_t> narrow_items_;        // differences from the base
  std::vector<std::size_t> wide_offsets_{0};       // per wide row, into wide_items_
  std::vector<Index> wide_items_;
};

using Compressed_rows = Basic_compressed_rows<std::uint32_t>;

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
