// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The working arrays and the neighbourhoods made straight from triangles given by the
// numbers of their corners, without a halfedge structure. This holds for a whole mesh
// in which the triangles around every vertex form one fan and no edge is constrained:
// then N(T), the triangles sharing a vertex with T, is the union of the faces around
// T's three corners. feature_preserving_smoothing() takes this path for such a mesh,
// and the tool for a file that is one; the arrays are those of in_locality_order(),
// compute_face_neighborhoods() and make_working_mesh() over the same triangles, bit for
// bit (tested), so both give the library's result.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_TRIANGLE_ARRAYS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_TRIANGLE_ARRAYS_H

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/compressed_rows.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/locality.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/parallel_for.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/smoothing_loop.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/vec3.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/working_mesh.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Feature_preserving_smoothing {

constexpr Index no_face = (std::numeric_limits<Index>::max)();

// The triangles to smooth, as the numbers of their corners among `points`.
struct Triangle_input
{
  std::vector<Vec3> points;                   // by input vertex
  std::vector<Triangle> triangles;            // by input face
  std::vector<unsigned char> is_constrained;  // by input vertex; empty: none
};

// What the smoothing loop works on, and the way back to the input.
struct Triangle_arrays
{
  Working_arrays working;
  Compressed_rows neighbors;        // local face -> N(T), in increasing order
  std::vector<Index> input_vertex;  // local vertex -> input vertex
  std::vector<Index> input_face;    // local face -> input face (the locality order)
};

// The input faces in the order of the Morton curve through their centroids, the
// centroids summed as in_locality_order() sums them.
inline std::vector<Index> locality_order(const Triangle_input& input)
{
  std::vector<Vec3> centroids(input.triangles.size());
  for(std::size_t t = 0; t < centroids.size(); ++t)
  {
    Vec3 sum;
    for(Index v : input.triangles[t])
      sum += input.points[v];
    centroids[t] = (1.0 / 3.0) * sum;
  }
  return morton_order(centroids);
}

// The faces of the sorted rows `a`, `b` and `c`, once each and `self` left out, in
// increasing order, written at `out`, which has room for all three rows; returns how many.
inline std::size_t merge_rows(const Index_row& a, const Index_row& b, const Index_row& c, Index self, Index* out)
{
  const Index_row* rows[3] = {&a, &b, &c};
  std::size_t next[3] = {0, 0, 0};
  std::size_t count = 0;
  for(;;)
  {
    Index least = no_face;
    for(int r = 0; r < 3; ++r)
      if(next[r] < rows[r]->size())
        least = (std::min)(least, (*rows[r])[next[r]]);
    if(least == no_face)
      return count;
    for(int r = 0; r < 3; ++r)
      if(next[r] < rows[r]->size() && (*rows[r])[next[r]] == least)
        ++next[r];
    if(least != self)
      out[count++] = least;
  }
}

// N(T) of every face: the faces around its three corners, T left out, in increasing
// order. Each row is merged twice, independently per face: once for its extent (the
// layout of the rows), once to be stored.
template <typename ConcurrencyTag>
Compressed_rows vertex_sharing_neighbors(const std::vector<Triangle>& triangles, const Compressed_rows& vertex_faces)
{
  const auto merged = [&](std::size_t t, std::vector<Index>& row) {
    const Triangle& tri = triangles[t];
    const Index_row a = vertex_faces.row(tri[0]), b = vertex_faces.row(tri[1]), c = vertex_faces.row(tri[2]);
    row.resize(a.size() + b.size() + c.size());
    row.resize(merge_rows(a, b, c, Index(t), row.data()));
  };
  std::vector<Compressed_rows::Row_extent> extents(triangles.size());
  parallel_for<ConcurrencyTag>(triangles.size(), [&](std::size_t first, std::size_t last) {
    std::vector<Index> row;
    for(std::size_t t = first; t < last; ++t)
    {
      merged(t, row);
      extents[t] = Compressed_rows::extent_of(row.begin(), row.end());
    }
  });
  Compressed_rows rows(extents);
  parallel_for<ConcurrencyTag>(triangles.size(), [&](std::size_t first, std::size_t last) {
    std::vector<Index> row;
    for(std::size_t t = first; t < last; ++t)
    {
      merged(t, row);
      rows.fill_row(t, row.data());
    }
  });
  return rows;
}

// The face other than `t` around both `a` and `b` (the one across their edge), or
// `no_face` on a border.
inline Index face_across(const Compressed_rows& vertex_faces, Index a, Index b, Index t)
{
  const Index_row ra = vertex_faces.row(a), rb = vertex_faces.row(b);
  for(std::size_t i = 0, j = 0; i < ra.size() && j < rb.size();)
  {
    if(ra[i] < rb[j])
      ++i;
    else if(rb[j] < ra[i])
      ++j;
    else if(ra[i] == t)
      ++i, ++j;
    else
      return ra[i];
  }
  return no_face;
}

// The mean length of the distinct edges, each counted from the face with the smaller
// number, in the order of mean_edge_length() over a mesh.
inline double mean_edge_length_of_triangles(const Working_arrays& wm)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t t = 0; t < wm.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const Index a = wm.triangles[t][k], b = wm.triangles[t][(k + 2) % 3];
      const Index other = face_across(wm.vertex_faces, a, b, Index(t));
      if(other == no_face || other > t)
      {
        sum += length(wm.positions[a] - wm.positions[b]);
        ++count;
      }
    }
  return count == 0 ? 0.0 : sum / double(count);
}

// The arrays of `input`, whose triangles around every vertex form one fan: faces in
// locality order, vertices numbered as the faces first meet them, positions relative to
// the first, as make_working_mesh() makes them.
template <typename ConcurrencyTag>
Triangle_arrays make_triangle_arrays(const Triangle_input& input)
{
  Triangle_arrays arrays;
  Working_arrays& wm = arrays.working;
  arrays.input_face = locality_order(input);
  std::vector<Index> local_vertex(input.points.size(), no_face);
  wm.triangles.resize(input.triangles.size());
  for(std::size_t t = 0; t < wm.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const Index v = input.triangles[arrays.input_face[t]][k];
      if(local_vertex[v] == no_face)
      {
        local_vertex[v] = Index(arrays.input_vertex.size());
        arrays.input_vertex.push_back(v);
      }
      wm.triangles[t][k] = local_vertex[v];
    }
  if(!arrays.input_vertex.empty())
    wm.origin = input.points[arrays.input_vertex.front()];
  wm.positions.resize(arrays.input_vertex.size());
  wm.is_fixed.assign(arrays.input_vertex.size(), 0);
  for(std::size_t v = 0; v < arrays.input_vertex.size(); ++v)
  {
    wm.positions[v] = input.points[arrays.input_vertex[v]] - wm.origin;
    if(!input.is_constrained.empty())
      wm.is_fixed[v] = input.is_constrained[arrays.input_vertex[v]] ? 1 : 0;
  }
  wm.vertex_faces = incident_faces(wm.triangles, wm.positions.size());
  arrays.neighbors = vertex_sharing_neighbors<ConcurrencyTag>(wm.triangles, wm.vertex_faces);
  wm.mean_edge_length = mean_edge_length_of_triangles(wm);
  return arrays;
}

// The input points taken out of a Triangle_input while the loop runs: those of the
// vertices triangles use in local vertex order (the loop's anchors, in place of a copy of
// its own), the others aside, to be put back where they were.
struct Lent_points
{
  std::vector<Vec3> local;                     // by local vertex
  std::vector<std::pair<Index, Vec3>> unused;  // input vertices no triangle uses
  std::size_t number_of_input_points = 0;
};

// Takes `input.points` out of `input` (freed) into the order of `input_vertex`.
inline Lent_points lend_points(Triangle_input& input, const std::vector<Index>& input_vertex)
{
  Lent_points lent;
  lent.number_of_input_points = input.points.size();
  lent.local.resize(input_vertex.size());
  std::vector<unsigned char> is_used(input.points.size(), 0);
  for(std::size_t v = 0; v < input_vertex.size(); ++v)
  {
    lent.local[v] = input.points[input_vertex[v]];
    is_used[input_vertex[v]] = 1;
  }
  for(std::size_t i = 0; i < input.points.size(); ++i)
    if(!is_used[i])
      lent.unused.emplace_back(Index(i), input.points[i]);
  std::vector<Vec3>().swap(input.points);
  return lent;
}

// Puts the lent points back into `input.points`, those of the vertices that moved (not
// fixed, when `moved`) at their working positions, the others as they were, bit for bit.
inline void return_points(Lent_points& lent, const Working_arrays& wm, const std::vector<Index>& input_vertex,
                          bool moved, Triangle_input& input)
{
  input.points.resize(lent.number_of_input_points);
  for(std::size_t v = 0; v < input_vertex.size(); ++v)
    input.points[input_vertex[v]] = moved && !wm.is_fixed[v] ? wm.positions[v] + wm.origin : lent.local[v];
  for(const auto& [i, point] : lent.unused)
    input.points[i] = point;
  lent = Lent_points{};
}

// The smoothing of `input` as feature_preserving_smoothing() runs it: moves the points
// of the vertices that are not constrained (those no triangle uses stay) and, when
// `measures` is not null, gives the feature measure of every input face. Releases
// `input.triangles` once the working arrays hold them (in their own order), before the
// iterations: the caller keeps what it needs of them. The face numbering back to the
// input goes too when no measures are asked for. The points are lent to the loop as the
// anchors of its displacement bound and are back in `input.points` when it returns.
template <typename ConcurrencyTag>
Feature_preserving_smoothing_result smooth_triangles(Triangle_input& input, const Smoothing_settings& settings,
                                                     std::vector<double>* measures = nullptr)
{
  Triangle_arrays arrays = make_triangle_arrays<ConcurrencyTag>(input);
  const std::size_t number_of_input_faces = input.triangles.size();
  std::vector<Triangle>().swap(input.triangles);
  if(!measures)
    std::vector<Index>().swap(arrays.input_face);
  Lent_points lent = lend_points(input, arrays.input_vertex);
  std::vector<double> local_measures;
  const Feature_preserving_smoothing_result outcome =
    run_smoothing<ConcurrencyTag>(arrays.working, arrays.neighbors, settings, local_measures, &lent.local);
  return_points(lent, arrays.working, arrays.input_vertex, outcome.moved_vertices(), input);
  if(measures)
  {
    measures->assign(number_of_input_faces, 0.0);
    for(std::size_t t = 0; t < local_measures.size(); ++t)
      (*measures)[arrays.input_face[t]] = local_measures[t];
  }
  return outcome;
}

} // namespace Feature_preserving_smoothing
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif
