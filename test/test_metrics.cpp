// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The metrics of `fpsmooth compare` (src/metrics.cpp) against cases worked by hand.

#include "demo_cube.h"
#include "metrics.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using fpsmooth::Mesh;

namespace {

Mesh square_with_raised_corner(double h)
{
  return test_meshes::to_mesh<Mesh>({{{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}}, {{0, 1, 3}, {1, 2, 3}}});
}

} // namespace

TEST(CompareMetrics, IdenticalMeshesHaveZeroError)
{
  const Mesh cube = fpsmooth::make_grid_cube(3);
  const auto c = fpsmooth::compare_meshes(cube, cube);
  EXPECT_EQ(c.mean_normal_angle_degrees, 0.0);
  EXPECT_EQ(c.ev, 0.0);
  EXPECT_EQ(c.hausdorff_per_diagonal, 0.0);
  ASSERT_TRUE(c.volume_change.has_value());
  EXPECT_EQ(*c.volume_change, 0.0);
  EXPECT_EQ(c.faces_compared, cube.num_faces());
}

// A vertex no face uses (CGAL's cube-ouvert.off has one) is not on the surface: a mesh
// with one is at Hausdorff distance 0 from itself.
TEST(CompareMetrics, AnUnusedVertexIsNotPartOfTheHausdorffDistance)
{
  Mesh square = test_meshes::to_mesh<Mesh>({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 3}, {1, 2, 3}}});
  square.add_vertex(test_meshes::Point(0.5, 0.5, 3.0));
  EXPECT_EQ(fpsmooth::compare_meshes(square, square).hausdorff_per_diagonal, 0.0);
}

TEST(CompareMetrics, RaisedCornerByHand)
{
  const double h = 0.1;
  const Mesh reference = square_with_raised_corner(0.0);
  const Mesh result = square_with_raised_corner(h);
  const auto c = fpsmooth::compare_meshes(reference, result);
  // face 0 is unchanged; face 1 = (1,0,0) (1,1,h) (0,1,0) has normal (-h, -h, 1)/|.|
  const double tilt = std::acos(1.0 / std::sqrt(1 + 2 * h * h)) * 180 / CGAL_PI;
  EXPECT_NEAR(c.mean_normal_angle_degrees, tilt / 2, 1e-9);
  // only the raised vertex is off the reference, by h; its area is a third of face 1's
  const double area0 = 0.5, area1 = 0.5 * std::sqrt(1 + 2 * h * h);
  const double raised_area = area1 / 3, total_area = area0 + area1;
  EXPECT_NEAR(c.ev, std::sqrt(raised_area * h * h / total_area), 1e-12);
  const double mean_edge = (4 + std::sqrt(2.0)) / 5;
  EXPECT_NEAR(c.ev_per_edge, c.ev / mean_edge, 1e-12);
  EXPECT_NEAR(c.hausdorff_per_diagonal, h / std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(c.volume_change.has_value()); // open
}

TEST(CompareMetrics, ScaledCubeChangesVolumeNotNormals)
{
  const Mesh cube = fpsmooth::make_grid_cube(2);
  Mesh larger = cube;
  for(auto v : larger.vertices())
    larger.point(v) = CGAL::ORIGIN + 1.1 * (larger.point(v) - CGAL::ORIGIN);
  const auto c = fpsmooth::compare_meshes(cube, larger);
  EXPECT_NEAR(c.mean_normal_angle_degrees, 0.0, 1e-6);
  EXPECT_NEAR(*c.volume_change, 1.1 * 1.1 * 1.1 - 1, 1e-12);
}

TEST(CompareMetrics, DifferentFaceCountsAreRefused)
{
  EXPECT_THROW(fpsmooth::compare_meshes(fpsmooth::make_grid_cube(2), fpsmooth::make_grid_cube(3)),
               std::invalid_argument);
}


TEST(CompareMetrics, FoldedOverFacesAreCounted)
{
  const Mesh square = square_with_raised_corner(0.0);
  Mesh folded = square;
  // vertex 3 (0, 1, 0) through the edge (0, 1): face (0, 1, 3) turns over, face (1, 2, 3) does not
  folded.point(Mesh::Vertex_index(3)) = test_meshes::Point(0, -1, 0);
  EXPECT_EQ(fpsmooth::compare_meshes(square, square).faces_flipped, 0u);
  const auto c = fpsmooth::compare_meshes(square, folded);
  EXPECT_EQ(c.faces_flipped, 1u);
  EXPECT_NEAR(c.mean_normal_angle_degrees, 90.0, 1e-9); // 180 and 0 degrees
}
