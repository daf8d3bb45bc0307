// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small meshes built from polygon soups, for any FaceGraph the tests run on.
#ifndef FPSMOOTH_TEST_MESHES_H
#define FPSMOOTH_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace test_meshes {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Epick::Point_3;
using Vector = Epick::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Epick>;

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> triangles;
};

template <typename Mesh>
Mesh to_mesh(const Soup& soup)
{
  using P = typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<P> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, mesh);
  return mesh;
}

// Two triangles sharing the edge (0, 1); the second folded up by `fold` in z.
inline Soup two_triangles(double fold = 0.0)
{
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, -1, fold}}, {{0, 1, 2}, {0, 3, 1}}};
}

// A regular tetrahedron, outward oriented.
inline Soup tetrahedron()
{
  return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
}

// A strip of three triangles: the first and the last share only vertex 2.
inline Soup strip()
{
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}}, {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}}};
}

// An n x n grid of squares in z = 0 of side `size`, each split along the same diagonal.
inline Soup grid(int n, double size = 1.0)
{
  Soup soup;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      soup.points.push_back({size * i / n, size * j / n, 0.0});
  auto id = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return soup;
}

// The three visible faces of a unit cube corner at the origin, n x n squares each,
// as seen from (1, 1, 1): an open mesh with three sharp edges and a corner.
inline Soup cube_corner(int n)
{
  Soup soup;
  auto add_side = [&](int a, int b, int c) {
    const std::size_t base = soup.points.size();
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
      {
        std::array<double, 3> p{};
        p[a] = double(i) / n;
        p[b] = double(j) / n;
        p[c] = 0.0;
        soup.points.push_back(p);
      }
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        const std::size_t v0 = base + j * (n + 1) + i, v1 = v0 + 1, v2 = v0 + n + 2, v3 = v0 + n + 1;
        soup.triangles.push_back({v0, v1, v2});
        soup.triangles.push_back({v0, v2, v3});
      }
  };
  // sides z = 0 (axes x, y), x = 0 (axes y, z), y = 0 (axes z, x): normals -z, -x, -y
  add_side(0, 1, 2);
  add_side(1, 2, 0);
  add_side(2, 0, 1);
  // merge the duplicated points along the shared edges
  std::vector<std::array<double, 3>> merged;
  std::vector<std::size_t> remap(soup.points.size());
  for(std::size_t k = 0; k < soup.points.size(); ++k)
  {
    std::size_t found = merged.size();
    for(std::size_t m = 0; m < merged.size(); ++m)
      if(merged[m] == soup.points[k])
        found = m;
    if(found == merged.size())
      merged.push_back(soup.points[k]);
    remap[k] = found;
  }
  for(auto& t : soup.triangles)
    for(auto& v : t)
      v = remap[v];
  soup.points = merged;
  return soup;
}

// A torus of square cross-section, as bench/square_torus.py makes it: four flat bands
// meeting at four circular sharp edges, a closed grid of nu = 8 k vertices around the axis
// by nv = 4 k around the square (vertex (i, j) at i nv + j), 64 k^2 triangles, the square's
// side chosen so that both edge directions have the same length on the middle circle
// (radius 1). The faces with a vertex on an edge are 2 / k of all.
inline Soup square_torus(int k)
{
  const int nu = 8 * k, nv = 4 * k;
  const double pi = 3.14159265358979323846, half = pi * nv / (4.0 * nu);
  const std::array<std::array<double, 2>, 4> corners{{{1 + half, -half}, {1 + half, half}, {1 - half, half}, {1 - half, -half}}};
  Soup soup;
  for(int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * pi * i / nu;
    for(int j = 0; j < nv; ++j)
    {
      const int side = j / k;
      const double f = double(j % k) / k;
      const std::array<double, 2>&a = corners[side], &b = corners[(side + 1) % 4];
      const double r = a[0] + f * (b[0] - a[0]), z = a[1] + f * (b[1] - a[1]);
      soup.points.push_back({std::cos(u) * r, std::sin(u) * r, z});
    }
  }
  auto id = [nu, nv](int i, int j) { return std::size_t((i % nu) * nv + j % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return soup;
}

// Moves each point by Gaussian noise of deviation `sigma` along z only (for planes) or
// along all axes.
inline void perturb(Soup& soup, double sigma, unsigned seed, bool z_only)
{
  std::mt19937 engine(seed);
  std::normal_distribution<double> gaussian(0.0, sigma);
  for(auto& p : soup.points)
  {
    if(!z_only)
    {
      p[0] += gaussian(engine);
      p[1] += gaussian(engine);
    }
    p[2] += gaussian(engine);
  }
}

template <typename Mesh>
std::vector<std::array<double, 3>> positions(const Mesh& mesh)
{
  std::vector<std::array<double, 3>> result;
  for(auto v : vertices(mesh))
  {
    const auto& p = get(CGAL::vertex_point, mesh, v);
    result.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  return result;
}

// The faces of `result` whose normal points more than 90 degrees from the same face's
// normal in `clean` (folded over); the meshes share their faces.
template <typename Mesh>
std::size_t folded_faces(const Mesh& clean, const Mesh& result)
{
  std::size_t count = 0;
  for(auto f : faces(clean))
    count += CGAL::Polygon_mesh_processing::compute_face_normal(f, clean) *
               CGAL::Polygon_mesh_processing::compute_face_normal(f, result) < 0;
  return count;
}

} // namespace test_meshes

#endif
