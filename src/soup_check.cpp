// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "soup_check.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cstdint>
#include <limits>

namespace fpsmooth {
namespace {

template <typename Polygon>
bool has_repeated_vertex(const Polygon& polygon)
{
  if(polygon.size() == 3)
    return polygon[0] == polygon[1] || polygon[1] == polygon[2] || polygon[0] == polygon[2];
  std::vector<std::size_t> sorted(polygon.begin(), polygon.end());
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// The corner of a polygon at a vertex v: the vertex before v and the one after it.
struct Corner
{
  std::uint32_t before, after;
};

// Whether the corners at one vertex v use every oriented edge once and form a single
// fan. The edge v-b leaves v at the corner whose `after` is b and enters it at the one
// whose `before` is b, so each `after` and each `before` must occur once; then corner
// (a, b) continues into the one corner whose `before` is b (the polygon across the edge
// v-b), the corners form paths and cycles, and one of them must take them all.
bool corners_form_one_fan(const Corner* corners, std::size_t count)
{
  // the corner whose `member` is `key`, or `count`: a scan at the usual valences, a
  // binary search over sorted positions at a huge one (a hostile fan of a million faces)
  std::vector<std::uint32_t> by_before, by_after;
  if(count > 64)
  {
    by_before.resize(count);
    for(std::uint32_t c = 0; c < count; ++c)
      by_before[c] = c;
    by_after = by_before;
    std::sort(by_before.begin(), by_before.end(), [&](auto x, auto y) { return corners[x].before < corners[y].before; });
    std::sort(by_after.begin(), by_after.end(), [&](auto x, auto y) { return corners[x].after < corners[y].after; });
    for(std::size_t k = 1; k < count; ++k)
      if(corners[by_before[k]].before == corners[by_before[k - 1]].before ||
         corners[by_after[k]].after == corners[by_after[k - 1]].after)
        return false;
  }
  else
    for(std::size_t c = 1; c < count; ++c)
      for(std::size_t d = 0; d < c; ++d)
        if(corners[c].before == corners[d].before || corners[c].after == corners[d].after)
          return false;
  const auto find = [&](std::uint32_t Corner::*member, std::uint32_t key, const std::vector<std::uint32_t>& sorted) {
    if(sorted.empty())
      return std::size_t(std::find_if(corners, corners + count, [&](const Corner& o) { return o.*member == key; }) -
                         corners);
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), key,
                                     [&](std::uint32_t c, std::uint32_t k) { return corners[c].*member < k; });
    return it != sorted.end() && corners[*it].*member == key ? std::size_t(*it) : count;
  };
  const auto following = [&](std::size_t c) { return find(&Corner::before, corners[c].after, by_before); };
  const auto preceding = [&](std::size_t c) { return find(&Corner::after, corners[c].before, by_after); };
  // each `before` and each `after` occurs once, so walking from corner 0 either closes
  // a cycle back at 0 or ends; then the rest of a path lies the other way
  std::size_t visited = 1;
  std::size_t next = following(0);
  for(std::size_t c = 0; next != count && next != 0 && visited <= count; next = following(c = next))
    ++visited;
  if(next == 0)
    return visited == count;
  for(std::size_t c = 0, previous = preceding(0); previous != count && visited <= count; previous = preceding(c = previous))
    ++visited;
  return visited == count;
}

template <typename Polygons>
bool every_vertex_has_one_fan(const Polygons& polygons, std::size_t number_of_points)
{
  std::vector<std::size_t> offsets(number_of_points + 1, 0);
  for(const auto& polygon : polygons)
    for(std::size_t v : polygon)
      ++offsets[v + 1];
  for(std::size_t v = 0; v < number_of_points; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<Corner> corners(offsets.back());
  std::vector<std::size_t> filled(offsets.begin(), offsets.end() - 1);
  for(const auto& polygon : polygons)
  {
    const std::size_t n = polygon.size();
    for(std::size_t k = 0; k < n; ++k)
      corners[filled[polygon[k]]++] = {std::uint32_t(polygon[(k + n - 1) % n]), std::uint32_t(polygon[(k + 1) % n])};
  }
  for(std::size_t v = 0; v < number_of_points; ++v)
    if(offsets[v + 1] > offsets[v] && !corners_form_one_fan(corners.data() + offsets[v], offsets[v + 1] - offsets[v]))
      return false;
  return true;
}

template <typename Polygons>
bool is_a_polygon_mesh(const Polygons& polygons, std::size_t number_of_points)
{
  for(const auto& polygon : polygons)
    if(polygon.size() < 3 || has_repeated_vertex(polygon))
      return false;
  return every_vertex_has_one_fan(polygons, number_of_points);
}

} // namespace

bool is_polygon_soup_a_polygon_mesh(const std::vector<std::vector<std::size_t>>& polygons, std::size_t number_of_points)
{
  if(number_of_points >= (std::numeric_limits<std::uint32_t>::max)())
    return CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons); // packed edges need 32-bit indices
  return is_a_polygon_mesh(polygons, number_of_points);
}

bool is_polygon_soup_a_polygon_mesh(const Face_list& polygons, std::size_t number_of_points)
{
  if(number_of_points >= (std::numeric_limits<std::uint32_t>::max)())
    return CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons.to_vectors());
  return is_a_polygon_mesh(polygons, number_of_points);
}

} // namespace fpsmooth
