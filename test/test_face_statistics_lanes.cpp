// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The SIMD lanes of face_statistics_block() against the scalar face_statistics(), bit
// for bit (face_statistics_block.h). Built twice: with the project's flags, and as
// fpsmooth_lane_tests_contracted with -ffp-contract=fast, as a project that includes the
// headers without the project's -ffp-contract=off would build it.

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_statistics_block.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;

TEST(FeatureMeasureEq7Eq8, FaceStatisticsBlockEqualsFaceStatisticsBitForBit)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  std::mt19937 engine(5);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::size_t faces = 64 * fps::statistics_lanes;
  std::vector<fps::Vec3> normals(faces);
  std::vector<double> areas(faces);
  for(std::size_t i = 0; i < faces; ++i)
  {
    const bool degenerate = uniform(engine) < 0.1;
    const fps::Vec3 v{gaussian(engine), gaussian(engine), 1.0 + gaussian(engine)};
    normals[i] = degenerate ? fps::Vec3{} : (1.0 / fps::length(v)) * v;
    areas[i] = degenerate ? 0.0 : uniform(engine);
  }
  fps::Compressed_rows rows;
  std::uniform_int_distribution<std::size_t> face(0, faces - 1);
  for(std::size_t i = 0; i < faces; ++i)
  {
    const std::size_t block = i / fps::statistics_lanes;
    const std::size_t longest = block % 4 == 0 ? 12 : block % 4 == 1 ? 16 : block % 4 == 2 ? 32 : 40;
    std::vector<fps::Index> row(std::uniform_int_distribution<std::size_t>(0, longest)(engine));
    for(fps::Index& j : row)
      j = fps::Index(face(engine));
    rows.push_row(row.begin(), row.end());
  }
  std::vector<double> overflow;
  fps::Face_statistics block[fps::statistics_lanes];
  auto same_bits = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; };
  std::size_t folded = 0, near_means = 0;
  for(const fps::Feature_side side : {fps::Feature_side::NEAREST_NORMAL, fps::Feature_side::NEAR_MEAN})
    for(std::size_t first = 0; first < faces; first += fps::statistics_lanes)
    {
      fps::face_statistics_block(first, rows, normals, areas, overflow, side, block);
      for(std::size_t l = 0; l < fps::statistics_lanes; ++l)
      {
        const fps::Face_statistics one =
          fps::face_statistics(first + l, rows.row(first + l), normals, areas, overflow, side);
        EXPECT_TRUE(same_bits(block[l].mean, one.mean)) << first + l;
        EXPECT_TRUE(same_bits(block[l].nearest, one.nearest)) << first + l;
        EXPECT_TRUE(same_bits(block[l].measure, one.measure)) << first + l;
        EXPECT_EQ(block[l].folded, one.folded) << first + l;
        folded += one.folded;
        const fps::Vec3 e = fps::face_statistics(first + l, rows.row(first + l), normals, areas, overflow).nearest;
        near_means += side == fps::Feature_side::NEAR_MEAN && !same_bits(one.nearest, e);
      }
    }
  // the random normals turn some faces against their neighbourhoods, not all
  EXPECT_GT(folded, 0u);
  EXPECT_LT(folded, faces);
  // the near mean differs from the nearest normal wherever the nearest third holds more than one
  EXPECT_GT(near_means, faces / 2);
}

