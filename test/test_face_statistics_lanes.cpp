// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The SIMD lanes of filtered_faces_block() against the scalar filtered_face(), bit for
// bit (face_statistics_block.h). Built twice: with the project's flags, and as
// fpsmooth_lane_tests_contracted with -ffp-contract=fast, as a project that includes the
// headers without the project's -ffp-contract=off would build it.

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_statistics_block.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace fps = PMP::internal::Feature_preserving_smoothing;

namespace {

// 64 blocks of faces with random normals (a tenth degenerate), areas and neighbourhoods of
// up to 12, 16, 32 and 40 faces, by block.
struct Random_faces
{
  std::vector<fps::Vec3> normals;
  std::vector<double> areas;
  fps::Compressed_rows rows;
};

Random_faces random_faces(unsigned int seed)
{
  std::mt19937 engine(seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::size_t faces = 64 * fps::statistics_lanes;
  Random_faces r;
  r.normals.resize(faces);
  r.areas.resize(faces);
  for(std::size_t i = 0; i < faces; ++i)
  {
    const bool degenerate = uniform(engine) < 0.1;
    const fps::Vec3 v{gaussian(engine), gaussian(engine), 1.0 + gaussian(engine)};
    r.normals[i] = degenerate ? fps::Vec3{} : (1.0 / fps::length(v)) * v;
    r.areas[i] = degenerate ? 0.0 : uniform(engine);
  }
  std::uniform_int_distribution<std::size_t> face(0, faces - 1);
  for(std::size_t i = 0; i < faces; ++i)
  {
    const std::size_t block = i / fps::statistics_lanes;
    const std::size_t longest = block % 4 == 0 ? 12 : block % 4 == 1 ? 16 : block % 4 == 2 ? 32 : 40;
    std::vector<fps::Index> row(std::uniform_int_distribution<std::size_t>(0, longest)(engine));
    for(fps::Index& j : row)
      j = fps::Index(face(engine));
    r.rows.push_row(row.begin(), row.end());
  }
  return r;
}

bool same_bits(const fps::Vec3& a, const fps::Vec3& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

} // namespace

TEST(FeatureWeightedFilterEq10Eq11, FilteredFacesBlockEqualsFilteredFaceBitForBit)
{
  const Random_faces r = random_faces(5);
  const std::vector<fps::Vec3>& normals = r.normals;
  const std::vector<double>& areas = r.areas;
  const fps::Compressed_rows& rows = r.rows;
  const std::size_t faces = normals.size();
  std::vector<double> overflow;
  fps::Filtered_face block[fps::statistics_lanes];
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


// Guidance normals at high noise: the feature side blended with a guidance normal per face
// (guided_feature_side()), in the lanes as face by face, at a half and a whole share.
TEST(GuidanceNormalsAtHighNoise, FilteredFacesBlockEqualsFilteredFaceBitForBit)
{
  const Random_faces r = random_faces(7);
  const std::size_t faces = r.normals.size();
  std::vector<fps::Vec3> guidance(faces);
  for(std::size_t i = 0; i < faces; ++i) // a zero guidance normal on every seventh face
    guidance[i] = i % 7 == 0 ? fps::Vec3{} : r.normals[(i * 31 + 3) % faces];
  std::vector<double> overflow;
  fps::Filtered_face block[fps::statistics_lanes];
  std::size_t guided = 0;
  for(const double share : {0.5, 1.0})
    for(const fps::Feature_side side : {fps::Feature_side::NEAREST_NORMAL, fps::Feature_side::NEAR_MEAN})
      for(std::size_t first = 0; first < faces; first += fps::statistics_lanes)
      {
        const fps::Guidance_blend blend{&guidance, share};
        fps::filtered_faces_block(first, r.rows, r.normals, r.areas, overflow, side, 0.3, block, false, blend);
        for(std::size_t l = 0; l < fps::statistics_lanes; ++l)
        {
          const fps::Filtered_face one =
            fps::filtered_face(first + l, r.rows.row(first + l), r.normals, r.areas, overflow, side, 0.3, false, blend);
          EXPECT_TRUE(same_bits(block[l].target, one.target)) << first + l;
          EXPECT_TRUE(same_bits(block[l].measure, one.measure)) << first + l;
          const fps::Filtered_face unguided =
            fps::filtered_face(first + l, r.rows.row(first + l), r.normals, r.areas, overflow, side, 0.3, false);
          guided += !same_bits(one.target, unguided.target);
        }
      }
  // the guidance changes the target of most faces (not those with a zero guidance normal or a
  // zero normal of their own)
  EXPECT_GT(guided, 4 * faces / 2);
}

TEST(GuidanceNormalsAtHighNoise, GuidedFeatureSideKnownAnswers)
{
  const fps::Vec3 x{1, 0, 0}, y{0, 1, 0};
  // a zero guidance normal leaves the side as it is
  EXPECT_TRUE(same_bits(fps::guided_feature_side(x, fps::Vec3{}, 0.5), x));
  // a whole share is the guidance normal
  const fps::Vec3 whole = fps::guided_feature_side(x, y, 1.0);
  EXPECT_NEAR(whole.x, 0.0, 1e-15);
  EXPECT_NEAR(whole.y, 1.0, 1e-15);
  // half of each, normalised: the bisector
  const fps::Vec3 half = fps::guided_feature_side(x, y, 0.5);
  EXPECT_NEAR(half.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(half.y, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(half.z, 0.0, 1e-15);
  // opposite normals at half each cancel: the guidance normal
  const fps::Vec3 minus_y{0, -1, 0};
  EXPECT_TRUE(same_bits(fps::guided_feature_side(y, minus_y, 0.5), minus_y));
}
