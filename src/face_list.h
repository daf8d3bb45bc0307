// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The faces of a mesh file, each the list of its vertex numbers, in one flat array: a
// vector per face costs five times what its three numbers do (doc/performance.md,
// "Memory of a run").
#ifndef FPSMOOTH_FACE_LIST_H
#define FPSMOOTH_FACE_LIST_H

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace fpsmooth {

// The vertex numbers of one face of a Face_list, valid while the list is unchanged.
class Face_span
{
public:
  using value_type = std::size_t;
  using const_iterator = const std::uint32_t*;
  using iterator = const_iterator;

  Face_span(const std::uint32_t* first, const std::uint32_t* last) : first_(first), last_(last) {}
  const_iterator begin() const { return first_; }
  const_iterator end() const { return last_; }
  std::size_t size() const { return std::size_t(last_ - first_); }
  std::size_t operator[](std::size_t k) const { return first_[k]; }
  std::vector<std::size_t> to_vector() const { return std::vector<std::size_t>(first_, last_); }

private:
  const std::uint32_t* first_;
  const std::uint32_t* last_;
};

// A list of faces of any degrees. While every face has the same number of corners (a
// triangle mesh), no offsets are stored: 12 bytes per triangle.
class Face_list
{
public:
  Face_list() = default;
  Face_list(std::initializer_list<std::initializer_list<std::size_t>> faces)
  {
    for(const auto& face : faces)
      push_back(face);
  }
  explicit Face_list(const std::vector<std::vector<std::size_t>>& faces)
  {
    reserve_corners(faces.empty() ? 0 : faces.size() * faces.front().size());
    for(const auto& face : faces)
      push_back(face);
  }

  // Appends a face; throws std::length_error, and appends nothing, for a vertex number
  // past 32 bits.
  template <typename Range>
  void push_back(const Range& face)
  {
    for(auto v : face)
      if(std::uint64_t(v) > (std::numeric_limits<std::uint32_t>::max)())
        throw std::length_error("a face refers to vertex " + std::to_string(v) +
                                ", past the 4294967295 vertices a file may have");
    const std::size_t degree = std::size_t(std::end(face) - std::begin(face));
    if(offsets_.empty() && count_ > 0 && degree != degree_)
      store_offsets();
    for(auto v : face)
      vertices_.push_back(std::uint32_t(v));
    if(count_ == 0)
      degree_ = degree;
    if(!offsets_.empty())
      offsets_.push_back(vertices_.size());
    ++count_;
  }
  void push_back(std::initializer_list<std::size_t> face) { push_back<std::initializer_list<std::size_t>>(face); }

  // Room for `corners` vertex numbers in all.
  void reserve_corners(std::size_t corners) { vertices_.reserve(corners); }

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  Face_span operator[](std::size_t f) const
  {
    const std::size_t first = offsets_.empty() ? f * degree_ : offsets_[f];
    const std::size_t last = offsets_.empty() ? first + degree_ : offsets_[f + 1];
    return Face_span(vertices_.data() + first, vertices_.data() + last);
  }
  // The number of corners of every face, or 0 when the faces differ in degree (or none).
  std::size_t uniform_degree() const { return offsets_.empty() ? degree_ : 0; }

  class const_iterator
  {
  public:
    const_iterator(const Face_list* list, std::size_t f) : list_(list), f_(f) {}
    Face_span operator*() const { return (*list_)[f_]; }
    const_iterator& operator++()
    {
      ++f_;
      return *this;
    }
    bool operator!=(const const_iterator& other) const { return f_ != other.f_; }
    bool operator==(const const_iterator& other) const { return f_ == other.f_; }

  private:
    const Face_list* list_;
    std::size_t f_;
  };
  const_iterator begin() const { return const_iterator(this, 0); }
  const_iterator end() const { return const_iterator(this, count_); }

  // The faces as a vector of vectors, the form CGAL's polygon soup functions take.
  std::vector<std::vector<std::size_t>> to_vectors() const
  {
    std::vector<std::vector<std::size_t>> faces;
    faces.reserve(count_);
    for(Face_span face : *this)
      faces.push_back(face.to_vector());
    return faces;
  }

  friend bool operator==(const Face_list& a, const Face_list& b)
  {
    if(a.size() != b.size())
      return false;
    for(std::size_t f = 0; f < a.size(); ++f)
      if(a[f].to_vector() != b[f].to_vector())
        return false;
    return true;
  }
  friend bool operator!=(const Face_list& a, const Face_list& b) { return !(a == b); }

private:
  void store_offsets()
  {
    offsets_.reserve(count_ + 2);
    for(std::size_t f = 0; f <= count_; ++f)
      offsets_.push_back(f * degree_);
  }

  std::vector<std::uint32_t> vertices_;
  std::vector<std::size_t> offsets_; // count_ + 1 of them, or none while every face has degree_ corners
  std::size_t count_ = 0;
  std::size_t degree_ = 0;
};

} // namespace fpsmooth

#endif
