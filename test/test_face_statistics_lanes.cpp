// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The SIMD lanes of filtered_faces_block() against the scalar filtered_face(), bit for
// bit (face_statistics_block.h). Built twice: with the project's flags, and as
// fpsmooth_lane_tests_contracted with -ffp-contract=fast, as a project that includes the
// headers without the project's -ffp-contract=off would build it.

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_statistics_block.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;

TEST(FeatureWeightedFilterEq10Eq11, FilteredFacesBlockEqualsFilteredFaceBitForBit)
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
  fps::Filtered_face block[fps::statistics_lanes];
  auto same_bits = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; };
  std::size_t folded = 0, sheets = 0, near_means = 0, blends = 0;
  // sigma 0: eq. 11's weight is 0 or 1; 0.3: blends of the mean and the feature side; 100: the mean
  for(const double sigma : {0.0, 0.3, 100.0})
    for(const fps::Feature_side side : {fps::Feature_side::NEAREST_NORMAL, fps::Feature_side::NEAR_MEAN})
      for(std::size_t first = 0; first < faces; first += fps::statistics_lanes)
      {
        fps::filtered_faces_block(first, rows, normals, areas, overflow, side, sigma, block, true);
        for(std::size_t l = 0; l < fps::statistics_lanes; ++l)
        {
          const fps::Filtered_face one =
            fps::filtered_face(first + l, rows.row(first + l), normals, areas, overflow, side, sigma, true);
          EXPECT_TRUE(same_bits(block[l].target, one.target)) << first + l;
          EXPECT_TRUE(same_bits(block[l].measure, one.measure)) << first + l;
          EXPECT_EQ(block[l].folded, one.folded) << first + l;
          EXPECT_EQ(block[l].across_sheet, one.across_sheet) << first + l;
          folded += one.folded;
          sheets += one.across_sheet;
          const fps::Face_statistics parts =
            fps::face_statistics(first + l, rows.row(first + l), normals, areas, overflow, side);
          const fps::Vec3 e = fps::face_statistics(first + l, rows.row(first + l), normals, areas, overflow).nearest;
          near_means += side == fps::Feature_side::NEAR_MEAN && !same_bits(parts.nearest, e);
          blends += sigma == 0.3 && !same_bits(one.target, parts.mean) && !same_bits(one.target, parts.nearest);
        }
      }
  // each face counted once per sigma and side, or per sigma (near means), or per side (blends)
  folded /= 6, sheets /= 6, near_means /= 3, blends /= 2;
  // the random normals turn some faces against their neighbourhoods, not all
  EXPECT_GT(folded, 0u);
  EXPECT_LT(folded, faces);
  // some neighbourhoods hold normals more than 134 degrees apart (the random normals point
  // every way), not all
  EXPECT_GT(sheets, 0u);
  EXPECT_LT(sheets, faces);
  // the near mean differs from the nearest normal wherever the nearest third holds more than one
  EXPECT_GT(near_means, faces / 2);
  // at sigma 0.3 most faces get a true blend of eq. 10, neither of its two ends
  EXPECT_GT(blends, faces / 2);
}

