// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Awkward meshes through the library: each must give finite positions with the vertex
// count and connectivity it came with; scaling or translating the input scales or
// translates the output; results are deterministic across runs and thread counts.

#include "demo_cube.h"
#include "metrics.h"
#include "noise.h"
#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace dp = PMP::denoising_parameters;
using namespace test_meshes;

namespace {

using Mesh = Surface_mesh;

std::vector<std::vector<std::size_t>> connectivity(const Mesh& mesh)
{
  std::vector<std::vector<std::size_t>> faces;
  for(auto f : mesh.faces())
  {
    faces.emplace_back();
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      faces.back().push_back(std::size_t(v));
  }
  return faces;
}

// Smooths `mesh` with every filter and checks what must hold for any input.
void expect_harmless_for_every_filter(const Mesh& mesh, unsigned int iterations = 30)
{
  for(auto filter : {PMP::Normal_filter::FEATURE_WEIGHTED, PMP::Normal_filter::MEAN,
                     PMP::Normal_filter::ANGLE_MEDIAN, PMP::Normal_filter::NEAREST, PMP::Normal_filter::BILATERAL,
                     PMP::Normal_filter::GUIDED})
  {
    Mesh smoothed = mesh;
    PMP::feature_preserving_smoothing(smoothed, dp::normal_filter(filter).number_of_iterations(iterations));
    EXPECT_EQ(smoothed.num_vertices(), mesh.num_vertices());
    EXPECT_EQ(connectivity(smoothed), connectivity(mesh));
    for(const auto& p : positions(smoothed))
      for(double c : p)
        ASSERT_TRUE(std::isfinite(c)) << "filter " << int(filter);
  }
}

Soup noisy_grid(int n, unsigned seed)
{
  Soup soup = grid(n);
  perturb(soup, 0.2 / n, seed, true);
  return soup;
}

// Appends `b` to `a` as a separate component, shifted by `offset` in x.
Soup merged(Soup a, const Soup& b, double offset)
{
  const std::size_t base = a.points.size();
  for(auto p : b.points)
    a.points.push_back({p[0] + offset, p[1], p[2]});
  for(auto t : b.triangles)
    a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return a;
}

// A disc of `n` triangles around one centre vertex, with its rim vertices perturbed.
Soup fan(std::size_t n)
{
  Soup soup;
  soup.points.push_back({0, 0, 0});
  for(std::size_t k = 0; k < n; ++k)
  {
    const double a = 2 * CGAL_PI * double(k) / double(n);
    soup.points.push_back({std::cos(a), std::sin(a), 0.05 * std::sin(7.0 * a)});
  }
  for(std::size_t k = 0; k < n; ++k)
    soup.triangles.push_back({0, 1 + k, 1 + (k + 1) % n});
  return soup;
}

Mesh transformed(const Mesh& mesh, double scale, const Vector& shift)
{
  Mesh copy = mesh;
  for(auto v : copy.vertices())
    copy.point(v) = CGAL::ORIGIN + scale * (copy.point(v) - CGAL::ORIGIN) + shift;
  return copy;
}

// The largest distance between corresponding vertices of `a`, and `b` mapped back by
// the inverse of (scale, shift).
double largest_difference(const Mesh& a, const Mesh& b, double scale, const Vector& shift)
{
  double largest = 0;
  for(auto v : a.vertices())
  {
    const Point back = CGAL::ORIGIN + ((b.point(v) - shift) - CGAL::ORIGIN) / scale;
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(a.point(v), back)));
  }
  return largest;
}

} // namespace

TEST(Robustness, BoundariesOpenGridSingleAndTwoTriangles)
{
  expect_harmless_for_every_filter(to_mesh<Mesh>(noisy_grid(8, 1)));
  expect_harmless_for_every_filter(to_mesh<Mesh>(Soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.3}}, {{0, 1, 2}}}));
  expect_harmless_for_every_filter(to_mesh<Mesh>(two_triangles(0.4)));
}

TEST(Robustness, SeveralConnectedComponents)
{
  const Soup three = merged(merged(noisy_grid(6, 2), noisy_grid(4, 3), 2.0), tetrahedron(), 5.0);
  const Mesh mesh = to_mesh<Mesh>(three);
  expect_harmless_for_every_filter(mesh);
  // components do not influence each other: the grid alone smooths the same (up to
  // rounding: the faces are renumbered along a curve through the whole mesh) once the
  // two values chosen from the whole input, sigma and the displacement bound, are given
  Mesh together = mesh, alone = to_mesh<Mesh>(noisy_grid(6, 2));
  PMP::feature_preserving_smoothing(together, dp::sigma(0.01).displacement_bound(0.05));
  PMP::feature_preserving_smoothing(alone, dp::sigma(0.01).displacement_bound(0.05));
  for(auto v : alone.vertices())
    EXPECT_LT(std::sqrt(CGAL::squared_distance(together.point(v), alone.point(v))), 1e-12);
}

TEST(Robustness, IsolatedVerticesStayAndCount)
{
  Mesh mesh = to_mesh<Mesh>(noisy_grid(5, 4));
  const auto lonely = mesh.add_vertex(Point(7, 8, 9));
  expect_harmless_for_every_filter(mesh);
  PMP::feature_preserving_smoothing(mesh);
  EXPECT_EQ(mesh.point(lonely), Point(7, 8, 9));
}

TEST(Robustness, ZeroAreaAndNeedleTriangles)
{
  Soup soup = noisy_grid(8, 5);
  soup.points[soup.triangles[20][1]] = soup.points[soup.triangles[20][0]];     // a point-like face
  const auto& t = soup.triangles[50];                                          // a needle: apex almost on the base
  soup.points[t[2]] = {0.5 * (soup.points[t[0]][0] + soup.points[t[1]][0]) + 1e-7,
                       0.5 * (soup.points[t[0]][1] + soup.points[t[1]][1]), soup.points[t[0]][2]};
  expect_harmless_for_every_filter(to_mesh<Mesh>(soup));
}

TEST(Robustness, DuplicateFacesWithOppositeOrientation)
{
  // the two sides of one triangle, a closed "pillow", next to a grid
  const Soup pillow{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}};
  expect_harmless_for_every_filter(to_mesh<Mesh>(merged(noisy_grid(4, 6), pillow, 3.0)));
}

TEST(Robustness, VertexOfValence400)
{
  const Mesh mesh = to_mesh<Mesh>(fan(400));
  EXPECT_EQ(degree(Mesh::Vertex_index(0), mesh), 400u);
  // the angle median is O(k^2) per face for neighbourhoods of k = 400 faces: few iterations
  expect_harmless_for_every_filter(mesh, 3);
}

TEST(Robustness, ScalingAndTranslationCommuteWithSmoothing)
{
  const Mesh cube = fpsmooth::make_grid_cube(6);
  Mesh noisy = cube;
  fpsmooth::add_gaussian_noise(noisy, 0.3, fpsmooth::mean_edge_length(cube), 2, fpsmooth::Noise_direction::NORMAL);
  Mesh reference = noisy;
  PMP::feature_preserving_smoothing(reference);
  const double edge = fpsmooth::mean_edge_length(noisy);
  struct Case { double scale; Vector shift; double tolerance; };
  // scaling by a power of two rounds nothing differently: no length, area or threshold
  // of the call is absolute, so the result is the reference's, scaled. Other scales and
  // shifts round differently, and rank-based choices (the nearest normal, the near mean's
  // cut) may go the other way between two distances equal to rounding, which moves a
  // vertex by more than rounding and, over the loop, its neighbours: at 1e6 one such
  // turn moves a vertex by 1e-3 edge lengths (with the vertex update's A^(3/4) weights)
  for(const Case& c : {Case{1048576.0, CGAL::NULL_VECTOR, 1e-12}, Case{1.0 / 1048576.0, CGAL::NULL_VECTOR, 1e-12},
                       Case{1e6, CGAL::NULL_VECTOR, 1e-2}, Case{1e-6, CGAL::NULL_VECTOR, 1e-8},
                       Case{1.0, Vector(1e6, -2e6, 3e6), 1e-6},
                       // 1e3 away, a mesh of edges 1.7e-7 long is itself rounded to 7e-7 edge lengths
                       Case{1e-6, Vector(1e3, 1e3, 0), 2e-6}})
  {
    Mesh moved = transformed(noisy, c.scale, c.shift);
    PMP::feature_preserving_smoothing(moved);
    EXPECT_LT(largest_difference(reference, moved, c.scale, c.shift), c.tolerance * edge)
      << "scale " << c.scale << " shift " << c.shift;
  }
}

TEST(Robustness, ConstrainedBorderAndCornerVertices)
{
  Mesh grid_mesh = to_mesh<Mesh>(noisy_grid(8, 7));
  const Mesh before = grid_mesh;
  auto fixed = grid_mesh.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  for(auto v : grid_mesh.vertices())
    fixed[v] = grid_mesh.is_border(v);
  PMP::feature_preserving_smoothing(grid_mesh, CGAL::parameters::vertex_is_constrained_map(fixed));
  for(auto v : grid_mesh.vertices())
    if(fixed[v])
    {
      EXPECT_EQ(grid_mesh.point(v), before.point(v));
    }

  // the cube's corners held, its sharp edges as edge constraints
  const Mesh cube = fpsmooth::make_grid_cube(8);
  Mesh noisy = cube;
  fpsmooth::add_gaussian_noise(noisy, 0.3, fpsmooth::mean_edge_length(cube), 3, fpsmooth::Noise_direction::NORMAL);
  Mesh constrained = noisy;
  auto sharp = constrained.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(cube, 60, sharp); // same connectivity: the clean cube's edges
  auto corner = constrained.add_property_map<Mesh::Vertex_index, bool>("v:corner", false).first;
  std::size_t corners = 0;
  for(auto v : constrained.vertices())
  {
    int sharp_edges = 0;
    for(auto h : halfedges_around_target(constrained.halfedge(v), constrained))
      sharp_edges += sharp[edge(h, constrained)];
    corner[v] = sharp_edges >= 3;
    corners += corner[v];
  }
  EXPECT_EQ(corners, 8u);
  PMP::feature_preserving_smoothing(constrained, CGAL::parameters::edge_is_constrained_map(sharp)
                                                   .vertex_is_constrained_map(corner));
  for(auto v : constrained.vertices())
    if(corner[v])
    {
      EXPECT_EQ(constrained.point(v), noisy.point(v));
    }
  Mesh free = noisy;
  PMP::feature_preserving_smoothing(free);
  EXPECT_LE(fpsmooth::compare_meshes(cube, constrained).mean_normal_angle_degrees,
            fpsmooth::compare_meshes(cube, free).mean_normal_angle_degrees);
}

TEST(Robustness, DeterministicAcrossRunsAndThreadCounts)
{
  const Mesh cube = fpsmooth::make_grid_cube(20);
  Mesh noisy = cube;
  fpsmooth::add_gaussian_noise(noisy, 0.3, fpsmooth::mean_edge_length(cube), 4, fpsmooth::Noise_direction::RANDOM);
  auto smoothed = [&](int threads) {
    Mesh m = noisy;
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(std::max(threads, 1)));
#endif
    if(threads == 0)
      PMP::feature_preserving_smoothing<CGAL::Sequential_tag>(m);
    else
      PMP::feature_preserving_smoothing<CGAL::Parallel_if_available_tag>(m);
    return positions(m);
  };
  const auto first = smoothed(0);
  EXPECT_EQ(smoothed(0), first);
  EXPECT_EQ(smoothed(1), first);
  EXPECT_EQ(smoothed(2), first);
  EXPECT_EQ(smoothed(2), first);
}
