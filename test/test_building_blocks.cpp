// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Each building block against values worked out by hand on tiny meshes. Test names
// follow the paper's equations.

#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/face_statistics_block.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/fold_untangling.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/guided_filter.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/locality.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/mesh_triangles.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/smoothing_loop.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
using namespace test_meshes;

namespace {

using Mesh = Surface_mesh;
using face_descriptor = Mesh::Face_index;

std::vector<std::size_t> neighbor_list(const PMP::Face_neighborhoods<Mesh>& n, std::size_t i)
{
  return std::vector<std::size_t>(n.neighbors(i).begin(), n.neighbors(i).end());
}

Mesh::Property_map<face_descriptor, Vector> vector_map(Mesh& mesh, const std::string& name)
{
  return mesh.add_property_map<face_descriptor, Vector>(name, CGAL::NULL_VECTOR).first;
}

void expect_vector_near(const Vector& actual, const Vector& expected, double tolerance = 1e-12)
{
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  EXPECT_NEAR(actual.z(), expected.z(), tolerance);
}

Vector unit(const Vector& v) { return v / std::sqrt(v.squared_length()); }

// The mesh's own face normals, its neighbourhoods and the feature measures from them.
struct Measured_mesh
{
  Mesh mesh;
  Mesh::Property_map<face_descriptor, Vector> normals;
  Mesh::Property_map<face_descriptor, double> s;
  PMP::Face_neighborhoods<Mesh> n;

  explicit Measured_mesh(const Soup& soup)
    : mesh(to_mesh<Mesh>(soup)),
      normals(vector_map(mesh, "f:n")),
      s(mesh.add_property_map<face_descriptor, double>("f:s", -1).first),
      n(PMP::compute_face_neighborhoods(mesh))
  {
    PMP::compute_face_normals(mesh, normals);
    PMP::compute_face_feature_measures(n, normals, s);
  }
};

} // namespace

// N(T): the faces sharing at least one vertex with T, T excluded.
TEST(FaceNeighborhood, TwoTrianglesSeeEachOther)
{
  const Mesh mesh = to_mesh<Mesh>(two_triangles());
  const auto n = PMP::compute_face_neighborhoods(mesh);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(neighbor_list(n, 0), std::vector<std::size_t>{1});
  EXPECT_EQ(neighbor_list(n, 1), std::vector<std::size_t>{0});
}

TEST(FaceNeighborhood, TetrahedronFaceSeesTheOtherThree)
{
  const Mesh mesh = to_mesh<Mesh>(tetrahedron());
  const auto n = PMP::compute_face_neighborhoods(mesh);
  EXPECT_EQ(neighbor_list(n, 0), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(neighbor_list(n, 3), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(FaceNeighborhood, VertexSharingFacesCount)
{
  const Mesh mesh = to_mesh<Mesh>(strip());
  const auto n = PMP::compute_face_neighborhoods(mesh);
  EXPECT_EQ(neighbor_list(n, 0), (std::vector<std::size_t>{1, 2})); // 2 shares vertex 2 only
}

TEST(FaceNeighborhood, InteriorFaceOfRegularGridHasTwelveNeighbours)
{
  // valence-6 vertices: 3 x 6 incident faces, minus T counted thrice and the three edge
  // neighbours counted twice = 12 faces besides T
  const Mesh mesh = to_mesh<Mesh>(grid(6));
  const auto n = PMP::compute_face_neighborhoods(mesh);
  std::size_t largest = 0;
  for(std::size_t i = 0; i < n.size(); ++i)
    largest = std::max(largest, n.neighbors(i).size());
  EXPECT_EQ(largest, 12u);
}

TEST(FaceNeighborhood, StopsAtConstrainedEdges)
{
  Mesh mesh = to_mesh<Mesh>(two_triangles());
  auto constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  const auto shared = edge(halfedge(Mesh::Vertex_index(0), Mesh::Vertex_index(1), mesh).first, mesh);
  constrained[shared] = true;
  const auto n = PMP::compute_face_neighborhoods(mesh, CGAL::parameters::edge_is_constrained_map(constrained));
  EXPECT_TRUE(n.neighbors(0).empty());
  EXPECT_TRUE(n.neighbors(1).empty());
}

TEST(FaceNeighborhood, FaceRangeLimitsTheNeighbours)
{
  const Mesh mesh = to_mesh<Mesh>(tetrahedron());
  const std::vector<face_descriptor> some = {face_descriptor(0), face_descriptor(2)};
  const auto n = PMP::compute_face_neighborhoods(some, mesh);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n.face(1), face_descriptor(2));
  EXPECT_EQ(neighbor_list(n, 0), std::vector<std::size_t>{1});
}

// eqs. 2-3: m(T) = sum A(S) n(S) over N(T) with T, normalised.
TEST(MeanFilterEq2Eq3, AreaWeightedMeanOfTwoTriangles)
{
  Mesh mesh = to_mesh<Mesh>(two_triangles(1.0));
  auto normals = vector_map(mesh, "f:n");
  auto mean = vector_map(mesh, "f:m");
  PMP::compute_face_normals(mesh, normals);
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::mean_filter_face_normals(mesh, n, normals, mean);
  // face 0: (0,0,0) (1,0,0) (0,1,0): area 1/2, normal z; face 1: (0,0,0) (1,-1,1) (1,0,0)
  const Vector n1 = CGAL::cross_product(Vector(1, -1, 1), Vector(1, 0, 0));
  const double a1 = 0.5 * std::sqrt(n1.squared_length());
  const Vector expected = unit(0.5 * Vector(0, 0, 1) + a1 * unit(n1));
  expect_vector_near(mean[face_descriptor(0)], expected);
  expect_vector_near(mean[face_descriptor(1)], expected);
}

// eq. 9: e_i is the neighbour normal nearest to n_i, never n_i itself.
TEST(NearestFilterEq9, PicksTheClosestNeighbourNormal)
{
  Mesh mesh = to_mesh<Mesh>(tetrahedron());
  auto normals = vector_map(mesh, "f:n");
  auto nearest = vector_map(mesh, "f:e");
  normals[face_descriptor(0)] = Vector(0, 0, 1);
  normals[face_descriptor(1)] = unit(Vector(0, 1, 1));
  normals[face_descriptor(2)] = unit(Vector(0, 1, 3)); // the nearest to face 0
  normals[face_descriptor(3)] = Vector(0, 1, 0);
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::nearest_filter_face_normals(n, normals, nearest);
  expect_vector_near(nearest[face_descriptor(0)], unit(Vector(0, 1, 3)));
  expect_vector_near(nearest[face_descriptor(3)], unit(Vector(0, 1, 1)));
}

// Zheng et al. 2011: A(S) times the Gaussians of the centroid distance and of the
// normal distance, normalised; worked out by hand on two triangles.
TEST(BilateralFilterZheng2011, WeighsByAreaCentroidDistanceAndNormalDistance)
{
  Mesh mesh = to_mesh<Mesh>(two_triangles(1.0));
  auto normals = vector_map(mesh, "f:n");
  auto filtered = vector_map(mesh, "f:b");
  PMP::compute_face_normals(mesh, normals);
  const auto n = PMP::compute_face_neighborhoods(mesh);
  const double spatial = 0.4, range = 0.3;
  PMP::bilateral_filter_face_normals(mesh, n, normals, filtered, spatial, range);
  // face 0: (0,0,0) (1,0,0) (0,1,0); face 1: (0,0,0) (1,-1,1) (1,0,0)
  const Vector n0(0, 0, 1), n1 = unit(CGAL::cross_product(Vector(1, -1, 1), Vector(1, 0, 0)));
  const double a0 = 0.5, a1 = 0.5 * std::sqrt(CGAL::cross_product(Vector(1, -1, 1), Vector(1, 0, 0)).squared_length());
  const Vector c0(1.0 / 3, 1.0 / 3, 0), c1(2.0 / 3, -1.0 / 3, 1.0 / 3);
  const double spatial_weight = std::exp(-(c1 - c0).squared_length() / (2 * spatial * spatial));
  const double range_weight = std::exp(-(n1 - n0).squared_length() / (2 * range * range));
  expect_vector_near(filtered[face_descriptor(0)], unit(a0 * n0 + a1 * spatial_weight * range_weight * n1));
  expect_vector_near(filtered[face_descriptor(1)], unit(a1 * n1 + a0 * spatial_weight * range_weight * n0));
}

TEST(BilateralFilterZheng2011, IsTheMeanFilterWhenBothSigmasAreHuge)
{
  Soup soup = cube_corner(4);
  perturb(soup, 0.05, 1, false);
  Measured_mesh noisy(soup);
  auto mean = vector_map(noisy.mesh, "f:m");
  auto bilateral = vector_map(noisy.mesh, "f:b");
  PMP::mean_filter_face_normals(noisy.mesh, noisy.n, noisy.normals, mean);
  PMP::bilateral_filter_face_normals(noisy.mesh, noisy.n, noisy.normals, bilateral, 1e9, 1e9);
  for(auto f : faces(noisy.mesh))
    expect_vector_near(bilateral[f], mean[f], 1e-9);
}

TEST(BilateralFilterZheng2011, KeepsTheCleanCubeCornerWhereTheMeanRoundsIt)
{
  Measured_mesh corner(cube_corner(4));
  auto bilateral = vector_map(corner.mesh, "f:b");
  auto mean = vector_map(corner.mesh, "f:m");
  // normals 90 degrees apart are sqrt(2) apart: exp(-2 / (2 0.1^2)) = e^-100
  PMP::bilateral_filter_face_normals(corner.mesh, corner.n, corner.normals, bilateral, 1.0, 0.1);
  PMP::mean_filter_face_normals(corner.mesh, corner.n, corner.normals, mean);
  double mean_change = 0;
  for(auto f : faces(corner.mesh))
  {
    expect_vector_near(bilateral[f], corner.normals[f], 1e-12);
    mean_change = std::max(mean_change, std::sqrt((mean[f] - corner.normals[f]).squared_length()));
  }
  EXPECT_GT(mean_change, 0.1);
}

// eq. 1: the member of {T} u N(T) with the least sum of angles to the others.
namespace {

namespace fps = PMP::internal::Feature_preserving_smoothing;

// A strip of four triangles, each sharing an edge with the next, of unit area, with
// the normals given (patch_consistency() reads normals, areas and corners only).
struct Triangle_strip
{
  std::vector<fps::Triangle> triangles{{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5}};
  fps::Face_geometry geometry;
  std::vector<fps::Index> others{1, 2, 3};

  explicit Triangle_strip(const std::vector<fps::Vec3>& normals)
  {
    geometry.resize(4);
    geometry.normals = normals;
    std::fill(geometry.areas.begin(), geometry.areas.end(), 1.0);
  }
  fps::Patch_consistency patch_of_face_0() const
  {
    std::vector<fps::Index> scratch;
    return fps::patch_consistency(0, {others.data(), others.data() + others.size()}, triangles, geometry, scratch);
  }
};

fps::Vec3 unit_vector(double x, double y, double z)
{
  return fps::normalized_or_zero(fps::Vec3{x, y, z}, 0.0);
}

} // namespace

// Zhang et al. 2015, eq. 3: H(P) = (largest normal difference in P) x (largest across an
// edge of P) / (sum across the edges of P); by hand on a strip of four triangles.
TEST(GuidedFilterZhang2015, PatchConsistencyIsZeroWhenFlatAndLargestAcrossOneFeature)
{
  const fps::Vec3 up{0, 0, 1}, side = unit_vector(1, 0, 1), tilted = unit_vector(0.1, 0, 1);
  const double crease = fps::length(up - side), wobble = fps::length(up - tilted);

  const auto flat = Triangle_strip({up, up, up, up}).patch_of_face_0();
  EXPECT_EQ(flat.inconsistency, 0.0);
  EXPECT_NEAR(fps::length(flat.mean - up), 0.0, 1e-15);

  // one feature between faces 1 and 2: the largest difference, once across an edge
  const auto feature = Triangle_strip({up, up, side, side}).patch_of_face_0();
  EXPECT_NEAR(feature.inconsistency, crease * crease / (crease + fps::patch_variation_floor), 1e-12);
  EXPECT_NEAR(fps::length(feature.mean - fps::normalized_or_zero(2.0 * up + 2.0 * side, 0)), 0.0, 1e-15);

  // small variation on every edge: a third of the largest difference across one edge
  const auto noisy = Triangle_strip({up, tilted, up, tilted}).patch_of_face_0();
  EXPECT_NEAR(noisy.inconsistency, wobble * wobble / (3 * wobble + fps::patch_variation_floor), 1e-12);
  EXPECT_LT(noisy.inconsistency, feature.inconsistency);
}

TEST(GuidedFilterZhang2015, GuidanceIsTheMeanOfTheMostConsistentPatchAroundTheFace)
{
  const std::vector<fps::Vec3> normals{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {}}; // face 3 degenerate
  std::vector<fps::Patch_consistency> patches(4);
  patches[0] = {1.0, unit_vector(1, 0, 1)};
  patches[1] = {0.5, unit_vector(0, 1, 1)};
  patches[2] = {0.1, unit_vector(0, 0, 1)};
  patches[3] = {0.0, unit_vector(1, 1, 0)}; // the least, but of a degenerate face
  const std::vector<fps::Index> row{1, 2, 3};
  const fps::Vec3 g = fps::guidance_normal(0, {row.data(), row.data() + row.size()}, normals, patches);
  EXPECT_EQ(g.x, patches[2].mean.x);
  EXPECT_EQ(g.y, patches[2].mean.y);
  EXPECT_EQ(g.z, patches[2].mean.z);
}

// eq. 1 of Zhang et al.: with equal guidance normals and a huge spatial sigma every
// weight is the area, so it is the area-weighted mean of eqs. 2-3; guidance across a
// feature (here: face 3's) takes that face out.
TEST(GuidedFilterZhang2015, WeighsByAreaCentroidDistanceAndGuidanceDistance)
{
  const std::vector<fps::Vec3> normals{unit_vector(0, 0, 1), unit_vector(0.1, 0, 1), unit_vector(0, 0.2, 1),
                                       unit_vector(1, 0, 0)};
  Triangle_strip strip(normals);
  strip.geometry.areas = {1.0, 2.0, 0.5, 1.0};
  const fps::Index_row row{strip.others.data(), strip.others.data() + strip.others.size()};
  const std::vector<fps::Vec3> same(4, fps::Vec3{0, 0, 1});
  const fps::Vec3 all = fps::guided_normal(0, row, strip.geometry, same, 1e9, 0.35);
  const fps::Vec3 mean = fps::normalized_or_zero(1.0 * normals[0] + 2.0 * normals[1] + 0.5 * normals[2] + normals[3], 0);
  EXPECT_NEAR(fps::length(all - mean), 0.0, 1e-12);

  std::vector<fps::Vec3> guidance = same;
  guidance[3] = fps::Vec3{1, 0, 0}; // |g3 - g0| = sqrt(2): weight exp(-1 / 0.35^2 ) ~ 3e-4
  const fps::Vec3 one_side = fps::guided_normal(0, row, strip.geometry, guidance, 1e9, 0.35);
  const double w3 = std::exp(-2.0 / (2 * 0.35 * 0.35));
  const fps::Vec3 expected =
    fps::normalized_or_zero(1.0 * normals[0] + 2.0 * normals[1] + 0.5 * normals[2] + w3 * normals[3], 0);
  EXPECT_NEAR(fps::length(one_side - expected), 0.0, 1e-12);
}

namespace {

// A flat n x n grid with its middle vertex pushed sideways by 1.5 cells, past its
// neighbour: some of its triangles turn over in the plane (normal -z).
Soup grid_with_a_fold(int n)
{
  Soup soup = grid(n);
  soup.points[std::size_t((n / 2) * (n + 1) + n / 2)][0] += 1.5 / n;
  return soup;
}

// A soup as the loop's flat arrays: its triangles and its points.
struct Flat_soup
{
  std::vector<fps::Triangle> triangles;
  std::vector<fps::Vec3> positions;

  explicit Flat_soup(const Soup& soup)
  {
    for(const auto& t : soup.triangles)
      triangles.push_back({fps::Index(t[0]), fps::Index(t[1]), fps::Index(t[2])});
    for(const auto& p : soup.points)
      positions.push_back({p[0], p[1], p[2]});
  }
};

fps::Face_geometry geometry_of(const Soup& soup)
{
  const Flat_soup flat(soup);
  fps::Face_geometry geometry;
  fps::compute_face_geometry<CGAL::Sequential_tag>(flat.triangles, flat.positions, geometry);
  return geometry;
}

std::size_t faces_facing_down(const Mesh& mesh)
{
  std::size_t down = 0;
  for(auto f : faces(mesh))
    down += PMP::compute_face_normal(f, mesh).z() < 0;
  return down;
}

} // namespace

// Fold untangling, step 1: exactly the faces turned over (normal -z in a flat grid) are
// flagged, and none of the grid before the push; the feature-weighted pass, which
// flags them as it walks the neighbourhoods (in blocks of SIMD lanes and one by one),
// gives the same flags.
TEST(FoldUntangling, FlagsTheFacesTurnedOverInTheTangentPlane)
{
  for(const Soup& soup : {grid(8), grid_with_a_fold(8)})
  {
    const Mesh mesh = to_mesh<Mesh>(soup);
    const auto n = PMP::compute_face_neighborhoods(mesh);
    const fps::Face_geometry geometry = geometry_of(soup);
    std::vector<unsigned char> folded, folded_by_the_pass;
    const std::size_t count = fps::flag_folded_faces<CGAL::Sequential_tag>(n.rows(), geometry, folded);
    std::vector<fps::Vec3> targets;
    fps::filter_face_normals_pass<CGAL::Sequential_tag>(PMP::Normal_filter::FEATURE_WEIGHTED, n.rows(), geometry,
                                                        PMP::Feature_preserving_smoothing_result{0, 0.1},
                                                        fps::Feature_side::NEAR_MEAN, nullptr, &folded_by_the_pass,
                                                        targets);
    EXPECT_EQ(folded_by_the_pass, folded);
    std::size_t down = 0;
    for(std::size_t t = 0; t < folded.size(); ++t)
    {
      EXPECT_EQ(bool(folded[t]), geometry.normals[t].z < 0) << "face " << t;
      down += geometry.normals[t].z < 0;
    }
    EXPECT_EQ(count, down);
  }
  EXPECT_GT(faces_facing_down(to_mesh<Mesh>(grid_with_a_fold(8))), 0u);
}

// The rows keep narrow offsets while the items fit them and switch to std::size_t
// ones past that (here 8-bit offsets, past 255 items), the rows the same either way;
// rows spanning more than 65535 numbers (every 7th here) are stored as 32-bit indices,
// the others as 16-bit differences, and read back the same, in any order, empty or not.
TEST(CompressedRows, RowsAreTheSameWithNarrowAndWideOffsetsAndItems)
{
  using Rows = fps::Basic_compressed_rows<std::uint8_t>;
  std::vector<std::vector<fps::Index>> rows_in;
  for(fps::Index r = 0; r < 80; ++r)
  {
    std::vector<fps::Index> row(r % 9, 1000 * r);
    for(std::size_t k = 0; k < row.size(); ++k)
      row[k] += fps::Index(r % 7 == 0 ? 70000 * (row.size() - k) : 3 * k); // decreasing or increasing
    rows_in.push_back(row); // 316 items
  }
  rows_in.push_back({(std::numeric_limits<fps::Index>::max)() - 1, 0}); // the widest span
  rows_in.push_back({65535, 0});                                        // the widest narrow one
  Rows pushed;
  std::vector<std::size_t> offsets{0};
  std::vector<fps::Index> items;
  std::vector<Rows::Row_extent> extents;
  std::size_t wide = 0, narrow_items = 0;
  for(const auto& row : rows_in)
  {
    pushed.push_row(row.begin(), row.end());
    items.insert(items.end(), row.begin(), row.end());
    offsets.push_back(items.size());
    const bool is_wide = !row.empty() && *std::max_element(row.begin(), row.end()) -
                                             *std::min_element(row.begin(), row.end()) > 65535;
    wide += is_wide ? 1 : 0;
    narrow_items += is_wide ? 0 : row.size();
    EXPECT_EQ(pushed.has_wide_offsets(), narrow_items > 255);
    Rows::Row_extent e;
    e.size = row.size();
    if(!row.empty())
      e.least = *std::min_element(row.begin(), row.end()), e.greatest = *std::max_element(row.begin(), row.end());
    extents.push_back(e);
  }
  ASSERT_GT(narrow_items, 255u);
  ASSERT_EQ(wide, 10u); // rows 7, 14, 21, 35, 42, 49, 56, 70, 77 and the widest span
  const Rows built(offsets, items);
  Rows filled(extents);
  for(std::size_t r = rows_in.size(); r-- > 0;)
    filled.fill_row(r, rows_in[r].data());
  const Rows small({0, 2, 3}, {7, 8, 9});
  EXPECT_TRUE(built.has_wide_offsets());
  EXPECT_FALSE(small.has_wide_offsets());
  for(const Rows* rows : std::vector<const Rows*>{&pushed, &built, &filled})
  {
    ASSERT_EQ(rows->number_of_rows(), rows_in.size());
    EXPECT_EQ(rows->number_of_wide_rows(), wide);
    for(std::size_t r = 0; r < rows_in.size(); ++r)
    {
      const fps::Index_row row = rows->row(r);
      EXPECT_EQ(std::vector<fps::Index>(row.begin(), row.end()), rows_in[r]) << r;
      ASSERT_EQ(row.size(), rows_in[r].size());
      for(std::size_t k = 0; k < row.size(); ++k)
        EXPECT_EQ(row[k], rows_in[r][k]);
    }
  }
  EXPECT_EQ(std::vector<fps::Index>(small.row(0).begin(), small.row(0).end()), (std::vector<fps::Index>{7, 8}));
  EXPECT_EQ(small.row(1).size(), 1u);
}

// Step 2: a folded face takes the unit area-weighted mean of its unfolded neighbours'
// targets; a folded face with no unfolded neighbour and the unfolded faces keep theirs.
TEST(FoldUntangling, FoldedFacesTakeTheAreaWeightedTargetOfTheirUnfoldedNeighbours)
{
  fps::Compressed_rows rows;
  const std::vector<std::vector<fps::Index>> neighbors{{1, 2, 3}, {0, 2}, {0, 1}, {0}};
  for(const auto& row : neighbors)
    rows.push_row(row.begin(), row.end());
  fps::Face_geometry geometry;
  geometry.resize(4);
  geometry.areas = {1.0, 1.0, 3.0, 1.0};
  const std::vector<unsigned char> folded{1, 0, 0, 1};
  std::vector<fps::Vec3> targets{{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<fps::Vec3> before = targets;
  fps::give_folded_faces_their_neighbors_target<CGAL::Sequential_tag>(rows, geometry, folded, targets);
  const fps::Vec3 expected = unit_vector(3, 0, 1); // 1 x (0, 0, 1) + 3 x (1, 0, 0); face 3 is folded
  EXPECT_NEAR(fps::length(targets[0] - expected), 0.0, 1e-15);
  for(int t : {1, 2, 3})
    EXPECT_EQ(fps::length(targets[t] - before[t]), 0.0) << "face " << t;
}

// Step 3, through the library: moving vertices along normals only (eqs. 4-5) cannot turn
// the fold back; the tangential relaxation at folded faces does.
TEST(FoldUntangling, TurnsAFoldBackWhereMovingAlongNormalsCannot)
{
  const double inf = std::numeric_limits<double>::infinity();
  const auto free_moves =
    PMP::denoising_parameters::displacement_bound(inf).rms_displacement_bound(inf).tangential_smoothing(0.0);
  Mesh along_normals = to_mesh<Mesh>(grid_with_a_fold(8)), untangled = along_normals;
  const std::size_t down = faces_facing_down(along_normals);
  PMP::feature_preserving_smoothing(along_normals, free_moves.fold_untangling(0.0));
  const PMP::Feature_preserving_smoothing_result result =
    PMP::feature_preserving_smoothing(untangled, free_moves.fold_untangling(0.25));
  EXPECT_EQ(faces_facing_down(along_normals), down);
  EXPECT_EQ(faces_facing_down(untangled), 0u);
  EXPECT_EQ(result.folded_faces, down);
}

TEST(AngleMedianFilterEq1, PicksTheCentralNormal)
{
  Mesh mesh = to_mesh<Mesh>(strip()); // every window is the three faces
  auto normals = vector_map(mesh, "f:n");
  auto median = vector_map(mesh, "f:med");
  auto tilted = [](double degrees) {
    const double r = degrees * CGAL_PI / 180;
    return Vector(std::sin(r), 0, std::cos(r));
  };
  // angle sums: 0 deg: 10 + 40 = 50; 10 deg: 10 + 30 = 40; 40 deg: 40 + 30 = 70
  normals[face_descriptor(0)] = tilted(0);
  normals[face_descriptor(1)] = tilted(10);
  normals[face_descriptor(2)] = tilted(40);
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::angle_median_filter_face_normals(n, normals, median);
  for(auto f : faces(mesh))
    expect_vector_near(median[f], tilted(10));
}

// eqs. 7-8: s = mean of (d_j - median d)^2 over the neighbour distances d_j = |n_i - n_j|.
TEST(FeatureMeasureEq7Eq8, SortingNetworksSortLikeStdSortForEveryCount)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  std::mt19937 engine(7);
  std::uniform_int_distribution<int> value(0, 9); // many ties
  for(std::size_t n = 1; n <= fps::max_network_input; ++n)
    for(int trial = 0; trial < 200; ++trial)
    {
      std::vector<double> v(n);
      for(double& x : v)
        x = value(engine) * 0.5;
      std::vector<double> sorted = v;
      std::sort(sorted.begin(), sorted.end());
      fps::sort_by_network(v.data(), n);
      EXPECT_EQ(v, sorted) << n;
    }
}
TEST(FeatureMeasureEq7Eq8, SortingNetworksKeepOnlyTheExchangesBelowTheirCount)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  // Batcher's odd-even merge sort of 16 has 63 exchanges, 42 of them below 12; of 32, 191
  EXPECT_EQ(fps::sorting_network(16).size, 63u);
  EXPECT_EQ(fps::sorting_network(12).size, 42u);
  EXPECT_EQ(fps::sorting_network(32).size, 191u);
  EXPECT_EQ(fps::sorting_network(1).size, 0u);
}

// locality.h: the Morton order, and neighbourhoods numbered along it.
TEST(FaceNeighborhood, MortonCodesInterleaveTheBitsOfTheThreeAxes)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  EXPECT_EQ(fps::spread_bits(0x7), 0x49u);                          // 111 -> 1001001
  EXPECT_EQ(fps::spread_bits(0x1fffff), 0x1249249249249249ULL);     // all 21 bits
  // along x alone, the order is that of x; with NaN and infinity, still a permutation
  std::vector<fps::Vec3> points;
  for(int i = 9; i >= 0; --i)
    points.push_back({double(i), 0.0, 0.0});
  const std::vector<fps::Index> along_x = fps::morton_order(points);
  for(std::size_t k = 0; k < along_x.size(); ++k)
    EXPECT_EQ(along_x[k], fps::Index(9 - k));
  points[3].y = std::numeric_limits<double>::quiet_NaN();
  points[5].z = std::numeric_limits<double>::infinity();
  std::vector<fps::Index> order = fps::morton_order(points);
  std::sort(order.begin(), order.end());
  for(std::size_t k = 0; k < order.size(); ++k)
    EXPECT_EQ(order[k], fps::Index(k));
}

TEST(FaceNeighborhood, LocalityOrderKeepsEveryNeighbourhood)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  Soup soup = cube_corner(6);
  perturb(soup, 0.01, 3, false);
  const Mesh mesh = to_mesh<Mesh>(soup);
  const auto original = PMP::compute_face_neighborhoods(mesh);
  const auto renumbered =
    PMP::compute_face_neighborhoods(fps::in_locality_order(faces(mesh), mesh, get(CGAL::vertex_point, mesh)), mesh);
  ASSERT_EQ(renumbered.size(), original.size());
  std::vector<std::size_t> original_number(num_faces(mesh));
  for(std::size_t i = 0; i < original.size(); ++i)
    original_number[original.face(i)] = i;
  std::vector<bool> seen(original.size(), false);
  for(std::size_t t = 0; t < renumbered.size(); ++t)
  {
    const std::size_t i = original_number[renumbered.face(t)];
    EXPECT_FALSE(seen[i]);
    seen[i] = true;
    std::vector<face_descriptor> now, before;
    for(auto j : renumbered.neighbors(t))
      now.push_back(renumbered.face(j));
    for(auto j : original.neighbors(i))
      before.push_back(original.face(j));
    std::sort(now.begin(), now.end());
    EXPECT_EQ(now, before) << t;
    EXPECT_TRUE(std::is_sorted(renumbered.neighbors(t).begin(), renumbered.neighbors(t).end()));
  }
}

// The arrays of the flat path (triangle_arrays.h) against those of the halfedge path,
// bit for bit, for a whole mesh: with borders, closed, with an isolated vertex.
template <typename ConcurrencyTag>
void expect_flat_arrays_equal_halfedge_arrays(const Soup& soup)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  const Mesh mesh = to_mesh<Mesh>(soup);
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto vim = get(CGAL::vertex_index, mesh);
  const auto fim = get(CGAL::face_index, mesh);
  const auto none = CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>();
  const auto n = PMP::compute_face_neighborhoods(fps::in_locality_order(faces(mesh), mesh, vpm), mesh);
  const fps::Working_mesh<Mesh> wm = fps::make_working_mesh(mesh, n.faces(), vpm, none, vim, fim);

  const auto input = fps::whole_mesh_triangles(faces(mesh), mesh, vpm, none,
                                               CGAL::Static_boolean_property_map<Mesh::Edge_index, false>(), vim, fim);
  ASSERT_TRUE(input.has_value());
  const fps::Triangle_arrays flat = fps::make_triangle_arrays<ConcurrencyTag>(*input);
  ASSERT_EQ(flat.input_face.size(), n.size());
  for(std::size_t t = 0; t < n.size(); ++t)
  {
    EXPECT_EQ(flat.input_face[t], std::size_t(n.face(t)));
    EXPECT_EQ(flat.working.triangles[t], wm.triangles[t]);
    const auto a = flat.neighbors.row(t), b = n.neighbors(t);
    EXPECT_EQ(std::vector<fps::Index>(a.begin(), a.end()), std::vector<fps::Index>(b.begin(), b.end())) << t;
  }
  ASSERT_EQ(flat.input_vertex.size(), wm.vertices.size());
  EXPECT_EQ(std::memcmp(&flat.working.origin, &wm.origin, sizeof(fps::Vec3)), 0);
  for(std::size_t v = 0; v < wm.vertices.size(); ++v)
  {
    EXPECT_EQ(flat.input_vertex[v], std::size_t(wm.vertices[v]));
    EXPECT_EQ(std::memcmp(&flat.working.positions[v], &wm.positions[v], sizeof(fps::Vec3)), 0);
    const auto a = flat.working.vertex_faces.row(v), b = wm.vertex_faces.row(v);
    EXPECT_EQ(std::vector<fps::Index>(a.begin(), a.end()), std::vector<fps::Index>(b.begin(), b.end()));
  }
  EXPECT_EQ(flat.working.mean_edge_length, wm.mean_edge_length);
}

TEST(TriangleArrays, FlatPathGivesTheHalfedgePathsArraysBitForBit)
{
  Soup open = grid(12);
  perturb(open, 0.01, 5, false);
  Soup closed = tetrahedron();
  Soup with_isolated = cube_corner(5);
  perturb(with_isolated, 0.01, 6, false);
  with_isolated.points.push_back({9, 9, 9});
  for(const Soup* soup : {&open, &closed, &with_isolated})
  {
    expect_flat_arrays_equal_halfedge_arrays<CGAL::Sequential_tag>(*soup);
    expect_flat_arrays_equal_halfedge_arrays<CGAL::Parallel_if_available_tag>(*soup);
  }
}

TEST(TriangleArrays, MeshWithRemovedVerticesIsSmoothedAsTheSameMeshWithout)
{
  // removed elements stay in a Surface_mesh until collect_garbage(), and the vertices'
  // indices then run past num_vertices()
  Soup soup = grid(8);
  perturb(soup, 0.02, 7, true);
  Mesh with_garbage;
  const auto removed = with_garbage.add_vertex(Point(5, 5, 5));
  Mesh clean = to_mesh<Mesh>(soup);
  with_garbage.join(clean);
  with_garbage.remove_vertex(removed);
  ASSERT_TRUE(with_garbage.has_garbage());
  PMP::feature_preserving_smoothing(with_garbage);
  PMP::feature_preserving_smoothing(clean);
  EXPECT_EQ(positions(with_garbage), positions(clean)); // the live vertices, in the same order
}

TEST(TriangleArrays, OnlyAWholeManifoldMeshWithoutConstrainedEdgesTakesTheFlatPath)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  Mesh mesh = to_mesh<Mesh>(grid(4));
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto vim = get(CGAL::vertex_index, mesh);
  const auto fim = get(CGAL::face_index, mesh);
  const auto no_vertex = CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>();
  auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  EXPECT_TRUE(fps::whole_mesh_triangles(faces(mesh), mesh, vpm, no_vertex, ecm, vim, fim).has_value());
  std::vector<face_descriptor> some(faces(mesh).begin(), faces(mesh).end());
  some.pop_back();
  EXPECT_FALSE(fps::whole_mesh_triangles(some, mesh, vpm, no_vertex, ecm, vim, fim).has_value());
  some.push_back(some.front()); // as many faces, one twice
  EXPECT_FALSE(fps::whole_mesh_triangles(some, mesh, vpm, no_vertex, ecm, vim, fim).has_value());
  ecm[*edges(mesh).begin()] = true;
  EXPECT_FALSE(fps::whole_mesh_triangles(faces(mesh), mesh, vpm, no_vertex, ecm, vim, fim).has_value());
}

TEST(FeatureMeasureEq7Eq8, MedianDeviationIsEq7ForEverySize)
{
  // sizes on both sides of the networks' 16 and 32 and of the nth_element fallback
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  std::mt19937 engine(11);
  std::uniform_real_distribution<double> value(0.0, 2.0);
  for(std::size_t n = 1; n <= 40; ++n)
  {
    std::vector<double> distances(n);
    for(double& d : distances)
      d = value(engine);
    std::vector<double> sorted = distances;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[(n - 1) / 2]; // x_((N+1)/2), the lower middle one
    double expected = 0;
    for(double d : sorted)
      expected += (d - median) * (d - median);
    expected /= double(n);
    EXPECT_NEAR(fps::median_deviation(distances.data(), distances.size()), expected, 1e-15) << n;
    EXPECT_EQ(distances.size(), n);
  }
}
TEST(FeatureMeasureEq7Eq8, OddCountUsesTheMiddleDistance)
{
  Mesh mesh = to_mesh<Mesh>(tetrahedron());
  auto normals = vector_map(mesh, "f:n");
  auto s = mesh.add_property_map<face_descriptor, double>("f:s", -1).first;
  normals[face_descriptor(0)] = Vector(0, 0, 1);
  normals[face_descriptor(1)] = Vector(0, 0, 1);  // d = 0
  normals[face_descriptor(2)] = Vector(1, 0, 0);  // d = sqrt 2
  normals[face_descriptor(3)] = Vector(0, 0, -1); // d = 2
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::compute_face_feature_measures(n, normals, s);
  const double r2 = std::sqrt(2.0);
  EXPECT_NEAR(s[face_descriptor(0)], (r2 * r2 + 0 + (2 - r2) * (2 - r2)) / 3, 1e-12);
}

TEST(FeatureMeasureEq7Eq8, EvenCountUsesTheLowerMiddleDistance)
{
  Mesh mesh = to_mesh<Mesh>(strip());
  auto normals = vector_map(mesh, "f:n");
  auto s = mesh.add_property_map<face_descriptor, double>("f:s", -1).first;
  normals[face_descriptor(0)] = Vector(0, 0, 1);
  normals[face_descriptor(1)] = Vector(1, 0, 0);  // d = sqrt 2
  normals[face_descriptor(2)] = Vector(0, 0, -1); // d = 2
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::compute_face_feature_measures(n, normals, s);
  const double r2 = std::sqrt(2.0);
  // median = sqrt 2 (the lower one): s = (0 + (2 - sqrt 2)^2) / 2
  EXPECT_NEAR(s[face_descriptor(0)], (2 - r2) * (2 - r2) / 2, 1e-12);
}

TEST(FeatureMeasureEq7Eq8, FlatSurfaceHasZeroMeasure)
{
  const Measured_mesh flat(grid(4));
  for(auto f : faces(flat.mesh))
    EXPECT_EQ(flat.s[f], 0.0);
  EXPECT_EQ(PMP::automatic_feature_sigma(flat.n, flat.s, flat.normals), 0.0);
}

TEST(AutomaticSigma, IsThreeQuartersOfTheMedianMeasure)
{
  Mesh mesh = to_mesh<Mesh>(grid(3));
  auto normals = vector_map(mesh, "f:n");
  auto s = mesh.add_property_map<face_descriptor, double>("f:s", 0).first;
  PMP::compute_face_normals(mesh, normals);
  const auto n = PMP::compute_face_neighborhoods(mesh);
  std::vector<double> values;
  for(std::size_t i = 0; i < n.size(); ++i)
  {
    s[n.face(i)] = double((i * 7) % n.size()); // a permutation of 0 .. 17
    values.push_back(s[n.face(i)]);
  }
  // 18 faces: the lower median of 0 .. 17 is 8
  EXPECT_DOUBLE_EQ(PMP::automatic_feature_sigma(n, s, normals), 0.75 * 8);
}

// eqs. 10-11: W(s) m + (1 - W(s)) e, normalised, W(s) = exp(-s^2 / 2 sigma^2).
TEST(FeatureWeightedFilterEq10Eq11, BlendsByTheGaussianWeight)
{
  Mesh mesh = to_mesh<Mesh>(strip());
  auto m = vector_map(mesh, "f:m");
  auto e = vector_map(mesh, "f:e");
  auto out = vector_map(mesh, "f:out");
  auto s = mesh.add_property_map<face_descriptor, double>("f:s", 0).first;
  for(auto f : faces(mesh))
  {
    m[f] = Vector(0, 0, 1);
    e[f] = Vector(1, 0, 0);
  }
  const double sigma = 0.1;
  s[face_descriptor(0)] = 0.0;   // W = 1: the mean
  s[face_descriptor(1)] = 0.1;   // W = exp(-1/2)
  s[face_descriptor(2)] = 10.0;  // W ~ 0: the nearest
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::feature_weighted_filter_face_normals(n, m, e, s, sigma, out);
  const double w = std::exp(-0.5);
  expect_vector_near(out[face_descriptor(0)], Vector(0, 0, 1));
  expect_vector_near(out[face_descriptor(1)], unit(Vector(1 - w, 0, w)));
  expect_vector_near(out[face_descriptor(2)], Vector(1, 0, 0));
}

// The near mean (doc/algorithm.md, "The near mean"): of the 12 neighbours, the nearest third
// by normal distance, ranks 0 to (12 - 1) / 3 = 3, and T itself, area-weighted and
// normalised; the nearest normal of eq. 9 without it. A degenerate neighbour takes no part.
TEST(FeatureWeightedFilterEq10Eq11, NearMeanAveragesTheNearestThirdOfTheNeighbourhood)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  EXPECT_EQ(fps::near_mean_rank(1), 0u);
  EXPECT_EQ(fps::near_mean_rank(3), 0u);
  EXPECT_EQ(fps::near_mean_rank(4), 1u);
  EXPECT_EQ(fps::near_mean_rank(12), 3u);
  EXPECT_EQ(fps::near_mean_rank(13), 4u);
  // face 0 points up; neighbour k leans by an angle growing with k, in a direction of its own
  std::vector<fps::Vec3> normals{{0, 0, 1}};
  std::vector<double> areas{1.0};
  for(int k = 1; k <= 13; ++k)
  {
    const double lean = 0.05 * k, turn = 2.0 * k;
    normals.push_back({std::sin(lean) * std::cos(turn), std::sin(lean) * std::sin(turn), std::cos(lean)});
    areas.push_back(1.0 + 0.1 * k);
  }
  normals.push_back(fps::Vec3{}); // a degenerate neighbour
  areas.push_back(0.0);
  // the row lists the neighbours out of order, the degenerate one among them
  const std::vector<fps::Index> row{7, 3, 12, 1, 14, 9, 4, 11, 2, 6, 10, 8, 5};
  fps::Compressed_rows rows;
  rows.push_row(row.begin(), row.end());
  std::vector<double> overflow;
  const fps::Face_statistics near =
    fps::face_statistics(0, rows.row(0), normals, areas, overflow, fps::Feature_side::NEAR_MEAN);
  const fps::Face_statistics nearest = fps::face_statistics(0, rows.row(0), normals, areas, overflow);
  // 12 usable neighbours: the four nearest are 1 to 4
  fps::Vec3 sum = areas[0] * normals[0];
  for(int k = 1; k <= 4; ++k)
    sum += areas[k] * normals[k];
  const fps::Vec3 expected = (1.0 / fps::length(sum)) * sum;
  EXPECT_NEAR(near.nearest.x, expected.x, 1e-15);
  EXPECT_NEAR(near.nearest.y, expected.y, 1e-15);
  EXPECT_NEAR(near.nearest.z, expected.z, 1e-15);
  EXPECT_EQ(nearest.nearest.x, normals[1].x); // eq. 9
  EXPECT_EQ(nearest.nearest.y, normals[1].y);
  // the mean and the measure do not depend on the feature side
  EXPECT_EQ(near.mean.x, nearest.mean.x);
  EXPECT_EQ(near.measure, nearest.measure);
}

TEST(FeatureWeightedFilterEq10Eq11, VanishingBlendFallsBackToTheNearestNormal)
{
  Mesh mesh = to_mesh<Mesh>(two_triangles());
  auto m = vector_map(mesh, "f:m");
  auto e = vector_map(mesh, "f:e");
  auto out = vector_map(mesh, "f:out");
  auto s = mesh.add_property_map<face_descriptor, double>("f:s", 0).first;
  const double sigma = 1.0;
  const double half_weight_s = std::sqrt(2 * std::log(2.0)); // W = 1/2
  for(auto f : faces(mesh))
  {
    m[f] = Vector(0, 0, 1);
    e[f] = Vector(0, 0, -1);
    s[f] = half_weight_s;
  }
  const auto n = PMP::compute_face_neighborhoods(mesh);
  PMP::feature_weighted_filter_face_normals(n, m, e, s, sigma, out);
  expect_vector_near(out[face_descriptor(0)], Vector(0, 0, -1));
}

// eqs. 4-6: P' = P + sum A(T) [PC . m(T)] m(T) / sum A(T).
TEST(VertexUpdateEq4Eq5Eq6, SingleTriangleBecomesFlatAtTheCentroidHeight)
{
  Soup soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.9}}, {{0, 1, 2}}};
  Mesh mesh = to_mesh<Mesh>(soup);
  auto target = vector_map(mesh, "f:t");
  target[face_descriptor(0)] = Vector(0, 0, 1);
  PMP::fit_vertices_to_face_normals(mesh, target);
  // each vertex moves along z to the centroid's height 0.3
  for(auto v : vertices(mesh))
    EXPECT_NEAR(mesh.point(v).z(), 0.3, 1e-15);
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(1)).x(), 1.0);
}

TEST(VertexUpdateEq4Eq5Eq6, AreaWeightsTheFacesAroundAVertex)
{
  // vertex 0 shared by a small and a large triangle with different targets
  Soup soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-2, 0, 0}, {0, -2, 0}}, {{0, 1, 2}, {0, 3, 4}}};
  Mesh mesh = to_mesh<Mesh>(soup);
  auto target = vector_map(mesh, "f:t");
  target[face_descriptor(0)] = Vector(1, 0, 0);
  target[face_descriptor(1)] = Vector(0, 1, 0);
  PMP::fit_vertices_to_face_normals(mesh, target, CGAL::parameters::vertex_is_constrained_map(
                                                      CGAL::Constant_property_map<Mesh::Vertex_index, bool>(false)));
  // P = 0; face 0: area 1/2, C = (1/3, 1/3, 0), PC.m = 1/3 -> (1/2)(1/3) x
  // face 1: area 2, C = (-2/3, -2/3, 0), PC.m = -2/3 -> 2 (-2/3) y; divided by 5/2
  const Point p = mesh.point(Mesh::Vertex_index(0));
  EXPECT_NEAR(p.x(), (0.5 / 3) / 2.5, 1e-15);
  EXPECT_NEAR(p.y(), (-4.0 / 3) / 2.5, 1e-15);
  EXPECT_EQ(p.z(), 0.0);
}

// The face weights w(T) = A(T)^q of the vertex update (doc/algorithm.md, "The vertex
// update's face weights"): known values, and the vertex of the test above with q = 0,
// 1/2 and 3/4 in place of the area.
TEST(VertexUpdateEq4Eq5Eq6, AreaExponentSetsTheFaceWeights)
{
  EXPECT_EQ(fps::face_weight(16.0, 1.0), 16.0);
  EXPECT_EQ(fps::face_weight(16.0, 0.75), 8.0);
  EXPECT_EQ(fps::face_weight(16.0, 0.5), 4.0);
  EXPECT_EQ(fps::face_weight(16.0, 0.0), 1.0);
  EXPECT_NEAR(fps::face_weight(8.0, 1.0 / 3.0), 2.0, 1e-15);
  for(double q : {0.0, 1.0 / 3.0, 0.5, 0.75, 1.0})
    EXPECT_EQ(fps::face_weight(0.0, q), 0.0) << "a degenerate face keeps the weight 0 at q = " << q;

  for(double q : {0.0, 0.5, 0.75})
  {
    Soup soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-2, 0, 0}, {0, -2, 0}}, {{0, 1, 2}, {0, 3, 4}}};
    Mesh mesh = to_mesh<Mesh>(soup);
    auto target = vector_map(mesh, "f:t");
    target[face_descriptor(0)] = Vector(1, 0, 0);
    target[face_descriptor(1)] = Vector(0, 1, 0);
    PMP::fit_vertices_to_face_normals(
      mesh, target,
      PMP::denoising_parameters::vertex_area_exponent(q).vertex_is_constrained_map(
        CGAL::Constant_property_map<Mesh::Vertex_index, bool>(false)));
    // areas 1/2 and 2, PC . m = 1/3 and -2/3, as above, weighed by A^q
    const double small = std::pow(0.5, q), large = std::pow(2.0, q);
    const Point p = mesh.point(Mesh::Vertex_index(0));
    EXPECT_NEAR(p.x(), small * (1.0 / 3) / (small + large), 1e-15) << "q = " << q;
    EXPECT_NEAR(p.y(), large * (-2.0 / 3) / (small + large), 1e-15) << "q = " << q;
    EXPECT_EQ(p.z(), 0.0);
  }
}

TEST(VertexUpdateEq4Eq5Eq6, ConstrainedAndOutsideVerticesStay)
{
  Soup soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.9}, {1, 1, 0.5}}, {{0, 1, 2}, {1, 3, 2}}};
  Mesh mesh = to_mesh<Mesh>(soup);
  auto target = vector_map(mesh, "f:t");
  for(auto f : faces(mesh))
    target[f] = Vector(0, 0, 1);
  auto fixed = mesh.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  fixed[Mesh::Vertex_index(2)] = true;
  const std::vector<face_descriptor> only_first = {face_descriptor(0)};
  PMP::fit_vertices_to_face_normals(only_first, mesh, target, CGAL::parameters::vertex_is_constrained_map(fixed));
  // vertices 1 and 2 touch face 1 (outside the range) or are constrained: only 0 moves
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(1)), Point(1, 0, 0));
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(2)), Point(0, 1, 0.9));
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(3)), Point(1, 1, 0.5));
  EXPECT_NEAR(mesh.point(Mesh::Vertex_index(0)).z(), 0.3, 1e-15);
}

TEST(VertexUpdateEq4Eq5Eq6, DegenerateFacesTakeNoPart)
{
  // face 1 has zero area (collinear points): vertex 3 has no usable face and stays
  Soup soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.9}, {2, 0, 0}}, {{0, 1, 2}, {0, 3, 1}}};
  Mesh mesh = to_mesh<Mesh>(soup);
  auto target = vector_map(mesh, "f:t");
  for(auto f : faces(mesh))
    target[f] = Vector(0, 0, 1);
  PMP::fit_vertices_to_face_normals(mesh, target);
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(3)), Point(2, 0, 0));
  EXPECT_NEAR(mesh.point(Mesh::Vertex_index(0)).z(), 0.3, 1e-15);
  for(auto v : vertices(mesh))
    EXPECT_TRUE(std::isfinite(mesh.point(v).z()));
}

// The vertices on a border (border_vertices()): those on an edge of one face only. The
// rim of an open fan, not its centre; none of a closed tetrahedron; the three pages of a
// book bound along one edge: the spine's two ends are on their pages' free edges, the
// spine itself (three faces) is no border.
TEST(VertexUpdateEq4Eq5Eq6, BorderVerticesAreThoseOnAnEdgeOfOneFace)
{
  const Flat_soup fan(Soup{{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {5, 5, 5}},
                           {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}});
  const auto border_of = [](const Flat_soup& soup) {
    return fps::border_vertices<CGAL::Sequential_tag>(
      soup.triangles, fps::incident_faces(soup.triangles, soup.positions.size()));
  };
  EXPECT_EQ(border_of(fan), (std::vector<unsigned char>{1, 1, 1, 1, 1, 0})); // 0 is on the open side
  const Flat_soup closed_fan(Soup{{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}},
                                  {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}});
  EXPECT_EQ(border_of(closed_fan), (std::vector<unsigned char>{0, 1, 1, 1, 1}));
  EXPECT_EQ(border_of(Flat_soup(tetrahedron())), (std::vector<unsigned char>(4, 0)));
  const Flat_soup book(Soup{{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
                            {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}});
  EXPECT_EQ(border_of(book), (std::vector<unsigned char>(5, 1)));
}

// The automatic root mean square bound's measure (fit_vertices_to_targets(), its
// Normal_moves): the squares of the free vertices' moves from their anchors along their
// fitted normals, the area-weighted means of their faces' targets; a border vertex's
// whole move. With every target (0, 0, 1) the rim vertices of a raised fan move up to
// the centroids' height and sideways by the tangential relaxation: without the border
// the squares read the moves up only, with it the rim's whole moves.
TEST(VertexUpdateEq4Eq5Eq6, NormalMovesReadTheMovesAlongTheFittedNormalsOnly)
{
  Soup fan{{{0, 0, 1}, {1, 0, 0}, {0, 1.5, 0}, {-1, 0, 0}, {0, -1, 0}, {5, 5, 5}},
           {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}};
  const Flat_soup flat(fan);
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, flat.positions.size());
  const std::vector<unsigned char> is_fixed{0, 0, 0, 0, 1, 0};
  fps::Face_geometry geometry;
  fps::compute_face_geometry<CGAL::Sequential_tag>(flat.triangles, flat.positions, geometry, false);
  const std::vector<fps::Vec3> targets(flat.triangles.size(), fps::Vec3{0, 0, 1});
  const fps::Vertex_update_weights weights{0.5, 0, nullptr};
  const fps::Displacement_limit limit{fps::Anchors{flat.positions.data(), fps::Vec3{}}, 10.0, nullptr};
  std::vector<fps::Vec3> moved;
  fps::Normal_moves moves;
  fps::fit_vertices_to_targets<CGAL::Sequential_tag>(flat.triangles, flat.positions, is_fixed, vertex_faces, geometry,
                                                    targets, moved, weights, limit, &moves);
  double up_squares = 0, move_squares = 0;
  for(std::size_t v : {0, 1, 2, 3})
  {
    const double up = moved[v].z - flat.positions[v].z;
    EXPECT_GT(up * up, 0.01) << v;
    up_squares += up * up;
    move_squares += fps::squared_length(moved[v] - flat.positions[v]);
  }
  EXPECT_EQ(moved[5].z, 5.0); // no face: free, but it stays
  EXPECT_EQ(moves.free_vertices, 5.0); // vertex 4 is fixed
  EXPECT_NEAR(moves.sum_of_squares, up_squares, 1e-15);
  EXPECT_NEAR(moves.rms(), std::sqrt(up_squares / 5), 1e-15);
  EXPECT_GT(move_squares, up_squares + 1e-4); // the sideways moves, left out
  // a border vertex's whole move counts: here the free rim vertices 1 to 3
  const std::vector<unsigned char> on_border = fps::border_vertices<CGAL::Sequential_tag>(flat.triangles, vertex_faces);
  fps::Normal_moves with_border{&on_border};
  fps::fit_vertices_to_targets<CGAL::Sequential_tag>(flat.triangles, flat.positions, is_fixed, vertex_faces, geometry,
                                                    targets, moved, weights, limit, &with_border);
  const double centre_up = moved[0].z - flat.positions[0].z;
  double expected = centre_up * centre_up;
  for(std::size_t v : {1, 2, 3})
    expected += fps::squared_length(moved[v] - flat.positions[v]);
  EXPECT_NEAR(with_border.sum_of_squares, expected, 1e-15);
  EXPECT_GT(with_border.sum_of_squares, up_squares + 1e-4);
  EXPECT_EQ(with_border.free_vertices, 5.0);
  // without a limit there is no anchor to measure from: nothing is written
  fps::Normal_moves untouched{nullptr, -1.0, -1.0};
  fps::fit_vertices_to_targets<CGAL::Sequential_tag>(flat.triangles, flat.positions, is_fixed, vertex_faces, geometry,
                                                    targets, moved, weights, fps::Displacement_limit{}, &untouched);
  EXPECT_EQ(untouched.sum_of_squares, -1.0);
  EXPECT_EQ(fps::Normal_moves{}.rms(), 0.0);
}

// The tangential relaxation along the features: known answers of along_features() on a
// flat patch, beside a crease and at a corner, and solve_identity_plus() against a
// product it undoes.
TEST(TangentialRelaxationAlongFeatures, KeepsTheMoveAlongACreaseAndStopsItAtACorner)
{
  const double spread = 0.1;
  const fps::Vec3 up{0, 0, 1}, move{0.3, -0.2, 0};
  // flat: every target normal is n, so S = 0 and the move stays
  fps::Symmetric3 flat;
  flat.add(2.0, up);
  const fps::Vec3 kept = fps::along_features(move, up, flat, 2.0, spread);
  EXPECT_NEAR(kept.x, move.x, 1e-15);
  EXPECT_NEAR(kept.y, move.y, 1e-15);
  EXPECT_NEAR(kept.z, 0.0, 1e-15);
  // a crease along y: sides tilted by +-h about it, areas 1 and 1; S has sin^2 h across it
  const double h = 25.0 * CGAL_PI / 180.0;
  fps::Symmetric3 crease;
  crease.add(1.0, fps::Vec3{std::sin(h), 0, std::cos(h)});
  crease.add(1.0, fps::Vec3{-std::sin(h), 0, std::cos(h)});
  const fps::Vec3 along = fps::along_features(move, up, crease, 2.0, spread);
  EXPECT_NEAR(along.x, move.x / (1 + std::sin(h) * std::sin(h) / spread), 1e-15);
  EXPECT_NEAR(along.y, move.y, 1e-15);
  EXPECT_NEAR(along.z, 0.0, 1e-15);
  // unequal areas tilt the mean normal, not the crease: the move along it still stays
  fps::Symmetric3 lopsided;
  const fps::Vec3 a{std::sin(h), 0, std::cos(h)}, b{-std::sin(h), 0, std::cos(h)};
  lopsided.add(3.0, a);
  lopsided.add(1.0, b);
  const fps::Vec3 n = fps::normalized_or_zero(3.0 * a + b, 0.0);
  const fps::Vec3 t{n.z, 0, -n.x}; // across the crease, orthogonal to n: S's eigenvector
  const double across = (3.0 * fps::dot(t, a) * fps::dot(t, a) + fps::dot(t, b) * fps::dot(t, b)) / 4.0;
  const fps::Vec3 lopsided_move = fps::along_features(fps::Vec3{0, 1, 0} + (-2.0) * t, n, lopsided, 4.0, spread);
  EXPECT_NEAR(lopsided_move.y, 1.0, 1e-14);
  EXPECT_NEAR(fps::dot(lopsided_move, t), -2.0 / (1 + across / spread), 1e-14);
  EXPECT_NEAR(fps::dot(lopsided_move, n), 0.0, 1e-14);
  // a cube corner seen along its diagonal: both tangential directions shrink, by
  // 1 + (1/3 * 2/3 * 3/2) / spread = 1 + (1/3) / spread (S's two equal eigenvalues)
  const fps::Vec3 diagonal = fps::normalized_or_zero(fps::Vec3{1, 1, 1}, 0.0);
  fps::Symmetric3 corner;
  for(const fps::Vec3& m : {fps::Vec3{1, 0, 0}, fps::Vec3{0, 1, 0}, fps::Vec3{0, 0, 1}})
    corner.add(1.0, m);
  const fps::Vec3 tangent{1 / std::sqrt(2.0), -1 / std::sqrt(2.0), 0};
  const fps::Vec3 stopped = fps::along_features(tangent, diagonal, corner, 3.0, spread);
  const double factor = 1 / (1 + (1.0 / 3.0) / spread);
  EXPECT_NEAR(stopped.x, factor * tangent.x, 1e-15);
  EXPECT_NEAR(stopped.y, factor * tangent.y, 1e-15);
  EXPECT_NEAR(stopped.z, 0.0, 1e-15);
  // solve_identity_plus undoes (I + s S) for an S with off-diagonal entries
  fps::Symmetric3 S;
  S.add(0.7, fps::Vec3{0.2, -0.5, 0.8});
  S.add(1.3, fps::Vec3{0.9, 0.1, -0.3});
  const fps::Vec3 x{0.4, -1.1, 2.5};
  const fps::Vec3 b_of_x = x + 3.0 * (S * x);
  const fps::Vec3 solved = fps::solve_identity_plus(S, 3.0, b_of_x);
  EXPECT_NEAR(solved.x, x.x, 1e-13);
  EXPECT_NEAR(solved.y, x.y, 1e-13);
  EXPECT_NEAR(solved.z, x.z, 1e-13);
}

// Small faces beside the features: along_features_strength() is 0 up to the small-face
// share of the mean area, 1 from twice it, linear between; along_features() with
// strength 0 leaves the move whole, with strength k it is (I + k S / spread)^-1.
TEST(TangentialRelaxationAlongFeatures, SmallFacesGetTheIsotropicRelaxation)
{
  const double share = fps::along_features_small_face_share;
  EXPECT_EQ(fps::along_features_strength(1.0, 4, 4.0), 1.0);            // equal faces
  EXPECT_EQ(fps::along_features_strength(2.0 * share, 5, 5.0), 1.0);    // at twice the share
  EXPECT_NEAR(fps::along_features_strength(1.5 * share, 6, 6.0), 0.5, 1e-15);
  EXPECT_EQ(fps::along_features_strength(share, 3, 3.0), 0.0);          // at the share
  EXPECT_EQ(fps::along_features_strength(0.01, 6, 6.0), 0.0);           // a sliver
  const double h = 30.0 * CGAL_PI / 180.0, spread = 0.1;
  fps::Symmetric3 crease;
  crease.add(1.0, fps::Vec3{std::sin(h), 0, std::cos(h)});
  crease.add(1.0, fps::Vec3{-std::sin(h), 0, std::cos(h)});
  const fps::Vec3 up{0, 0, 1}, move{0.3, -0.2, 0};
  const fps::Vec3 whole = fps::along_features(move, up, crease, 2.0, spread, 0.0);
  EXPECT_EQ(whole.x, move.x);
  EXPECT_EQ(whole.y, move.y);
  EXPECT_EQ(whole.z, move.z);
  const fps::Vec3 half = fps::along_features(move, up, crease, 2.0, spread, 0.5);
  EXPECT_NEAR(half.x, move.x / (1 + 0.5 * std::sin(h) * std::sin(h) / spread), 1e-15);
  EXPECT_NEAR(half.y, move.y, 1e-15);
}

// One vertex update at the middle vertex of a 90-degree ridge along y whose right side has
// the larger faces: the area-weighted centroid pulls the vertex off the ridge, to the
// right. Across the ridge the move along the features is 1 + k S / spread times shorter
// than the isotropic one, k the strength its smallest face gives (between 0 and 1 here),
// along it (y) the same. The two sides' normals are orthogonal, so with
// area shares w and 1 - w the spread across the ridge is S = w (1 - w) / (w^2 + (1 - w)^2).
TEST(TangentialRelaxationAlongFeatures, AVertexUpdateKeepsARidgeVertexOnTheRidge)
{
  Soup roof{{{0, -1, 1}, {0, 0.2, 1}, {0, 1, 1}, {-1, -1, 0}, {-1, 0, 0}, {-1, 1, 0},
             {2, 1, -1}, {2, 0, -1}, {2, -1, -1}},
            {{1, 0, 3}, {1, 3, 4}, {1, 4, 5}, {1, 5, 2}, {1, 2, 6}, {1, 6, 7}, {1, 7, 8}, {1, 8, 0}}};
  const Flat_soup flat(roof);
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, flat.positions.size());
  std::vector<unsigned char> is_fixed(flat.positions.size(), 1);
  is_fixed[1] = 0;
  fps::Face_geometry geometry;
  fps::compute_face_geometry<CGAL::Sequential_tag>(flat.triangles, flat.positions, geometry, false);
  const double r = 1 / std::sqrt(2.0);
  std::vector<fps::Vec3> targets(8, fps::Vec3{-r, 0, r});
  for(std::size_t t = 4; t < 8; ++t)
    targets[t] = fps::Vec3{r, 0, r};
  auto moved = [&](double spread) {
    std::vector<fps::Vec3> result;
    fps::fit_vertices_to_targets<CGAL::Sequential_tag>(flat.triangles, flat.positions, is_fixed, vertex_faces,
                                                      geometry, targets, result,
                                                      fps::Vertex_update_weights{0.5, 0, nullptr, spread});
    return result[1] - flat.positions[1];
  };
  double left = 0, total = 0;
  for(std::size_t t = 0; t < 8; ++t)
  {
    left += t < 4 ? geometry.areas[t] : 0.0;
    total += geometry.areas[t];
  }
  const double w = left / total, across = w * (1 - w) / (w * w + (1 - w) * (1 - w));
  EXPECT_LT(w, 0.4);
  // the smallest face's share of the mean area sets the strength (along_features_strength)
  const double smallest = *std::min_element(geometry.areas.begin(), geometry.areas.end());
  const double strength = 8 * smallest / total / fps::along_features_small_face_share - 1;
  ASSERT_GT(strength, 0.1);
  ASSERT_LT(strength, 0.9);
  const double spread = 0.1, shorter = 1 + strength * across / spread;
  const fps::Vec3 isotropic = moved(0.0), along = moved(spread);
  // the targets hold the vertex on both planes (eq. 5 moves it nowhere): the move is the relaxation
  EXPECT_GT(isotropic.x, 0.05);
  EXPECT_NEAR(along.x, isotropic.x / shorter, 1e-12);
  EXPECT_NEAR(along.z, isotropic.z / shorter, 1e-12);
  EXPECT_LT(isotropic.y, -0.01);
  EXPECT_NEAR(along.y, isotropic.y, 1e-15);
}

// The clean cube corner: three mutually orthogonal planes, so two face normals are either
// equal (distance 0) or a sqrt 2 apart. With a faces of its own plane and b of the
// others among N neighbours, the lower median is 0 when a > (N - 1) / 2, and then
// s = 2 b / N; otherwise it is sqrt 2 and s = 2 a / N.
TEST(FeatureMeasureEq7Eq8, CubeCornerByHand)
{
  const Measured_mesh corner(cube_corner(3));
  const auto& n = corner.n;
  const auto& normals = corner.normals;
  std::size_t at_features = 0;
  for(std::size_t i = 0; i < n.size(); ++i)
  {
    const Vector own = normals[n.face(i)];
    std::size_t a = 0, b = 0;
    for(auto j : n.neighbors(i))
      ((normals[n.face(j)] - own).squared_length() < 1e-20 ? a : b) += 1;
    const std::size_t count = a + b;
    const double expected = 2.0 * double(a > (count - 1) / 2 ? b : a) / double(count);
    EXPECT_NEAR(corner.s[n.face(i)], expected, 1e-12) << "face " << i;
    at_features += (b > 0);
  }
  EXPECT_GT(at_features, 0u);
}

TEST(FeaturePreservingFilters, CleanCubeCornerIsAFixedPointOfTheFeatureAndBilateralFiltersNotOfTheMean)
{
  const Mesh clean = to_mesh<Mesh>(cube_corner(4));
  Mesh feature = clean, mean = clean, bilateral = clean;
  // the filters themselves, with no displacement bound (which alone keeps a clean mesh)
  // and the paper's vertex update (the tangential relaxation evens out the triangles)
  const auto unbounded =
    PMP::denoising_parameters::displacement_bound(std::numeric_limits<double>::infinity()).tangential_smoothing(0.0).fold_untangling(0.0);
  PMP::feature_preserving_smoothing(feature, unbounded);
  // the automatic range sigma of a clean mesh is 0: the bilateral filter keeps it too
  PMP::feature_preserving_smoothing(bilateral, unbounded.normal_filter(PMP::Normal_filter::BILATERAL));
  PMP::feature_preserving_smoothing(mean, unbounded.normal_filter(PMP::Normal_filter::MEAN));
  double feature_move = 0, mean_move = 0, bilateral_move = 0;
  for(auto v : vertices(clean))
  {
    bilateral_move = std::max(bilateral_move, std::sqrt(CGAL::squared_distance(clean.point(v), bilateral.point(v))));
    feature_move = std::max(feature_move, std::sqrt(CGAL::squared_distance(clean.point(v), feature.point(v))));
    mean_move = std::max(mean_move, std::sqrt(CGAL::squared_distance(clean.point(v), mean.point(v))));
  }
  EXPECT_LT(feature_move, 1e-12);
  EXPECT_LT(bilateral_move, 1e-12);
  EXPECT_GT(mean_move, 0.01); // the mean rounds the edges and the corner
}

// The residual correlation of doc/algorithm.md, "The residual correlation stop", on a
// flat grid whose face normals are all +z, with displacements r along z worked out by
// hand: rho = sum (r_a r_b + r_b r_c + r_c r_a) / sum (r_a^2 + r_b^2 + r_c^2).
// A flat n x n grid as the residual correlation reads it: its triangles, its positions as
// the anchors, every face normal +z.
struct Flat_grid_residuals
{
  Soup soup;
  Flat_soup flat;
  fps::Anchors anchors;
  std::vector<fps::Vec3> normals;

  explicit Flat_grid_residuals(int n)
    : soup(grid(n)), flat(soup), anchors{flat.positions.data(), fps::Vec3{}},
      normals(flat.triangles.size(), fps::Vec3{0, 0, 1})
  {}
};

TEST(CurvatureFlow, TriangleCotangentsKnownAnswers)
{
  const auto near = [](const std::array<double, 3>& got, const std::array<double, 3>& want) {
    for(int k = 0; k < 3; ++k)
      EXPECT_NEAR(got[k], want[k], 1e-12) << k;
  };
  near(fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {0.0, 1.0, 1.0}); // right angle at a
  const double third = 1 / std::sqrt(3.0);
  near(fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}), {third, third, third});
  near(fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {-1, 1, 0}), {-1.0, 2.0, 3.0}); // 135 degrees at a
  near(fps::triangle_cotangents({0, 0, 3}, {0, 1, 3}, {0, 0, 5}), {0.0, 0.5, 2.0});   // any plane, any scale
  // cot(a) cot(b) + cot(b) cot(c) + cot(c) cot(a) = 1 on every proper triangle
  const std::array<double, 3> obtuse = fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {-1, 1, 0});
  EXPECT_NEAR(obtuse[0] * obtuse[1] + obtuse[1] * obtuse[2] + obtuse[2] * obtuse[0], 1.0, 1e-12);
  // a sliver (an angle of 180 degrees less 4e-7 radians at c) and a flat triangle: one
  // denominator, the largest cotangent at the cap, and the stiffness still positive
  // semidefinite (the sum of products at least 0), where cotangents clamped corner by
  // corner would read 1000, 1000 and -1000 (a sum of products of -1e6)
  for(const std::array<double, 3>& cot : {fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {0.5, 1e-7, 0}),
                                          fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {2, 0, 0})})
  {
    EXPECT_NEAR((std::max)({std::abs(cot[0]), std::abs(cot[1]), std::abs(cot[2])}),
                fps::curvature_flow_largest_cotangent, 1e-9);
    EXPECT_GE(cot[0] * cot[1] + cot[1] * cot[2] + cot[2] * cot[0], -1e-6);
    EXPECT_GE(cot[0] + cot[1] + cot[2], 0.0);
  }
  near(fps::triangle_cotangents({0, 0, 0}, {1, 0, 0}, {2, 0, 0}), {1000.0, -500.0, 1000.0});
  near(fps::triangle_cotangents({1, 1, 1}, {1, 1, 1}, {1, 1, 1}), {0.0, 0.0, 0.0}); // one point
}

TEST(CurvatureFlow, FlowStepKnownAnswersOnAGrid)
{
  const int n = 8;
  const Flat_soup flat(grid(n));
  const std::size_t vertices = flat.positions.size(), middle = std::size_t(n / 2 * (n + 1) + n / 2);
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, vertices);
  std::vector<unsigned char> held(vertices, 0);
  for(std::size_t v = 0; v < vertices; ++v)
    held[v] = v % (n + 1) == 0 || v % (n + 1) == std::size_t(n) || v <= std::size_t(n) || v >= vertices - n - 1;
  std::vector<fps::Vec3> next;
  // a plane is a fixed point: the cotangent Laplacian has linear precision
  ASSERT_TRUE(fps::curvature_flow_step(flat.triangles, vertex_faces, flat.positions, held, 1e-3, next));
  for(std::size_t v = 0; v < vertices; ++v)
    EXPECT_NEAR(fps::length(next[v] - flat.positions[v]), 0.0, 1e-12) << v;
  // one vertex raised: the step takes it down and its neighbours up, the border stays,
  // the positions solve (M + dt K) p' = M p, and a longer step goes farther
  std::vector<fps::Vec3> bump = flat.positions;
  bump[middle].z = 0.1;
  const double dt = 1e-3;
  ASSERT_TRUE(fps::curvature_flow_step(flat.triangles, vertex_faces, bump, held, dt, next));
  EXPECT_LT(next[middle].z, 0.1);
  EXPECT_GT(next[middle].z, 0.0);
  EXPECT_GT(next[middle + 1].z, 0.0);
  EXPECT_GT(next[middle + n + 1].z, 0.0);
  for(std::size_t v = 0; v < vertices; ++v)
  {
    if(held[v])
    {
      EXPECT_EQ(next[v].z, 0.0) << v;
    }
  }
  const fps::Flow_system system = fps::flow_system(flat.triangles, vertex_faces, bump, held, dt);
  for(std::size_t v = 0; v < vertices; ++v)
  {
    double row = system.diagonal[v] * next[v].z;
    for(std::size_t e = system.offsets[v]; e < system.offsets[v + 1]; ++e)
      row += system.values[e] * next[system.columns[e]].z;
    EXPECT_NEAR(row, system.rhs[v].z, 1e-12) << v;
  }
  std::vector<fps::Vec3> farther;
  ASSERT_TRUE(fps::curvature_flow_step(flat.triangles, vertex_faces, bump, held, 4 * dt, farther));
  EXPECT_LT(farther[middle].z, next[middle].z);
}

TEST(CurvatureFlow, FlowStepKeepsDegenerateAndIsolatedVerticesFinite)
{
  Flat_soup flat(grid(4));
  const std::size_t vertices = flat.positions.size();
  flat.positions[6] = flat.positions[7]; // two corners of faces merged: zero-area faces
  flat.positions.push_back({5, 5, 5});   // a vertex on no face
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, vertices + 1);
  std::vector<unsigned char> held(vertices + 1, 0);
  std::vector<fps::Vec3> next;
  ASSERT_TRUE(fps::curvature_flow_step(flat.triangles, vertex_faces, flat.positions, held, 1e-2, next));
  for(const fps::Vec3& p : next)
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  EXPECT_EQ(fps::length(next[vertices] - flat.positions[vertices]), 0.0); // no area: kept
}

TEST(CurvatureFlow, FlowStepConvergesOnASliver)
{
  // a grid whose middle vertex lies 1e-7 off the edge of two of its neighbours: with
  // cotangents clamped corner by corner the sliver's stiffness was indefinite and the
  // conjugate gradients failed at every step length
  const int n = 4;
  Flat_soup flat(grid(n));
  const std::size_t vertices = flat.positions.size(), middle = std::size_t(n / 2 * (n + 1) + n / 2);
  flat.positions[middle] = {0.4, 0.25 + 1e-7, 0.0};
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, vertices);
  std::vector<unsigned char> held(vertices, 0);
  for(std::size_t v = 0; v < vertices; ++v)
    held[v] = v % (n + 1) == 0 || v % (n + 1) == std::size_t(n) || v <= std::size_t(n) || v >= vertices - n - 1;
  for(double dt : {1e-4, 1e-2, 1.0})
  {
    std::vector<fps::Vec3> next;
    ASSERT_TRUE(fps::curvature_flow_step(flat.triangles, vertex_faces, flat.positions, held, dt, next)) << dt;
    const fps::Flow_system system = fps::flow_system(flat.triangles, vertex_faces, flat.positions, held, dt);
    for(std::size_t v = 0; v < vertices; ++v)
    {
      fps::Vec3 row = system.diagonal[v] * next[v];
      for(std::size_t e = system.offsets[v]; e < system.offsets[v + 1]; ++e)
        row += system.values[e] * next[system.columns[e]];
      EXPECT_NEAR(fps::length(row - system.rhs[v]), 0.0, 1e-8 * (1 + fps::length(system.rhs[v]))) << v;
      EXPECT_NEAR(next[v].z, 0.0, 1e-12) << v; // the plane's points stay in it
    }
  }
}

TEST(ResidualCorrelationStop, KnownAnswersOnAFlatGrid)
{
  const int n = 64; // 8192 faces: two blocks of the sums
  const Flat_grid_residuals g(n);
  const Soup& soup = g.soup;
  const std::vector<fps::Triangle>& triangles = g.flat.triangles;
  const std::vector<fps::Vec3>& input = g.flat.positions;
  const fps::Anchors& anchors = g.anchors;
  const std::vector<fps::Vec3>& normals = g.normals;
  const std::vector<fps::Untangling_move> none;
  auto correlation = [&](const std::function<double(std::size_t)>& r,
                         const std::vector<fps::Untangling_move>& moves = {}) {
    std::vector<fps::Vec3> moved = input;
    for(std::size_t v = 0; v < moved.size(); ++v)
      moved[v].z += r(v);
    return fps::residual_correlation<CGAL::Sequential_tag>(triangles, moved, anchors, moves, normals);
  };
  EXPECT_EQ(correlation([](std::size_t) { return 0.0; }), 0.0); // nothing moved: 0, no division
  EXPECT_NEAR(correlation([](std::size_t) { return 0.3; }), 1.0, 1e-12); // neighbours move together
  // rows alternating +1, -1: every triangle has two corners on one row and one on the
  // other, so its products are 1 - 1 - 1 and its squares 3
  EXPECT_NEAR(correlation([&](std::size_t v) { return (v / (n + 1)) % 2 ? -1.0 : 1.0; }), -1.0 / 3.0, 1e-12);
  // a smooth bulge: neighbours nearly equal
  EXPECT_GT(correlation([&](std::size_t v) { return 0.1 * soup.points[v][0] * soup.points[v][0]; }), 0.9);
  // independent noise: white
  std::mt19937 engine(5);
  std::normal_distribution<double> gaussian(0.0, 0.01);
  std::vector<double> noise(input.size());
  for(double& x : noise)
    x = gaussian(engine);
  EXPECT_LT(std::abs(correlation([&](std::size_t v) { return noise[v]; })), 0.05);
  // the fold untangling's moves are left out: a vertex moved by its untangling sum alone
  // has no residual (0.25: exact in the sums' single precision)
  std::vector<fps::Untangling_move> moves(input.size(), fps::Untangling_move::of(fps::Vec3{0, 0, 0.25}));
  EXPECT_EQ(correlation([](std::size_t) { return 0.25; }, moves), 0.0);
  // the same for every thread count: fixed blocks of faces, added in order
  std::vector<fps::Vec3> moved = input;
  for(std::size_t v = 0; v < moved.size(); ++v)
    moved[v].z += noise[v];
  EXPECT_EQ(fps::residual_correlation<CGAL::Parallel_if_available_tag>(triangles, moved, anchors, none, normals),
            fps::residual_correlation<CGAL::Sequential_tag>(triangles, moved, anchors, none, normals));
}

// Thin sheets in the residual correlation (doc/algorithm.md): a neighbourhood spans a
// thin sheet when its normal farthest from the face's and another are more than about
// 134 degrees apart (dot below -0.7), worked out by hand for the face's normal +z.
TEST(ThinSheetsInTheResidualCorrelation, SpansAThinSheetKnownAnswers)
{
  const fps::Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, zero{};
  const fps::Vec3 tilted{0, std::sqrt(0.5), -std::sqrt(0.5)}; // 135 degrees from +z
  const fps::Vec3 within{0, std::sqrt(0.75), -0.5};           // 120 degrees from +z
  const std::vector<fps::Vec3> normals{z, z, x, y, -1.0 * z, zero, tilted, within};
  std::vector<double> areas(normals.size(), 1.0);
  areas[5] = 0.0;
  fps::Compressed_rows rows;
  const std::vector<std::vector<fps::Index>> neighborhoods{
    {1, 2, 3},    // a cube's corner: 90 degrees apart at most
    {1, 2, 4},    // the other side's face, farthest from +z, against +z: a sheet
    {1, 5},       // a degenerate neighbour takes no part
    {1, 6},       // 135 degrees: a sheet
    {1, 7},       // 120 degrees: none
    {},           // no neighbour
  };
  for(const auto& row : neighborhoods)
    rows.push_row(row.begin(), row.end());
  const bool expected[] = {false, true, false, true, false, false};
  for(std::size_t r = 0; r < neighborhoods.size(); ++r)
  {
    // face 0, +z, with each neighbourhood; the scalar path gives the flag
    std::vector<double> overflow;
    const fps::Face_statistics statistics =
      fps::face_statistics(0, rows.row(r), normals, areas, overflow, fps::Feature_side::NEAREST_NORMAL, true);
    EXPECT_FALSE(fps::face_statistics(0, rows.row(r), normals, areas, overflow).across_sheet) << r; // not asked
    EXPECT_EQ(statistics.across_sheet, expected[r]) << r;
  }
  // a face across a sheet's rim, at right angles to both sides: its farthest neighbour is
  // one side's (the first of equal distances), and the other side's is opposite to it
  fps::Compressed_rows rim;
  const std::vector<fps::Index> across{0, 4, 3};
  rim.push_row(across.begin(), across.end());
  std::vector<double> overflow;
  EXPECT_TRUE(fps::face_statistics(2, rim.row(0), normals, areas, overflow, fps::Feature_side::NEAREST_NORMAL, true)
                .across_sheet);
  // a degenerate face spans nothing
  EXPECT_FALSE(fps::face_statistics(5, rim.row(0), normals, areas, overflow, fps::Feature_side::NEAREST_NORMAL, true)
                 .across_sheet);
}

TEST(ThinSheetFairing, ThinSheetFacesKnownAnswers)
{
  // thin_sheet_faces() flags what the filter's walk flags (spans_a_thin_sheet()): a face
  // whose neighbourhood holds both sides, one across the rim at right angles to both
  // sides; none at a cube's corner or 120 degrees apart, none with a degenerate normal
  const fps::Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, zero{};
  const fps::Vec3 within{0, std::sqrt(0.75), -0.5}; // 120 degrees from +z
  const std::vector<fps::Vec3> normals{z, z, x, y, -1.0 * z, zero, within};
  const std::vector<double> areas(normals.size(), 1.0);
  const std::vector<std::vector<fps::Index>> neighborhoods{
    {1, 2, 4}, // +z beside -z: a sheet
    {0, 2, 3}, // +z, x and y: a cube's corner
    {0, 4, 3}, // x across the rim between +z and -z
    {0, 6},    // 120 degrees apart
    {1, 2},    // -z beside +z and x: the pair lies in N(T), the face's own normal not in it
    {0, 4},    // a degenerate face spans nothing
    {3},       // 90 degrees
  };
  fps::Compressed_rows rows;
  for(const auto& row : neighborhoods)
    rows.push_row(row.begin(), row.end());
  const std::vector<unsigned char> flags = fps::thin_sheet_faces<CGAL::Sequential_tag>(rows, normals);
  EXPECT_EQ(flags, (std::vector<unsigned char>{1, 0, 1, 0, 0, 0, 0}));
  for(std::size_t i = 0; i < normals.size(); ++i)
  {
    std::vector<double> overflow;
    EXPECT_EQ(flags[i] == 1, fps::face_statistics(i, rows.row(i), normals, areas, overflow,
                                                  fps::Feature_side::NEAREST_NORMAL, true)
                               .across_sheet)
      << i;
  }
}

// thin_sheet_vertices() marks the vertices of the flagged faces, and the residual
// correlation then leaves out every face with a marked corner, unless those are more than
// half of the faces; on the flat grid of KnownAnswersOnAFlatGrid, by hand.
TEST(ThinSheetsInTheResidualCorrelation, TheCorrelationLeavesOutTheFacesBesideAFlaggedOne)
{
  const Flat_grid_residuals g(16);
  const std::vector<fps::Triangle>& triangles = g.flat.triangles;
  const std::vector<fps::Vec3>& input = g.flat.positions;
  const fps::Anchors& anchors = g.anchors;
  const std::vector<fps::Vec3>& normals = g.normals;
  const std::vector<fps::Untangling_move> none;
  std::mt19937 engine(3);
  std::normal_distribution<double> gaussian(0.0, 0.01);
  std::vector<fps::Vec3> moved = input;
  for(fps::Vec3& p : moved)
    p.z += gaussian(engine);
  std::vector<unsigned char> flagged(triangles.size(), 0), marked;
  EXPECT_FALSE(fps::thin_sheet_vertices(triangles, flagged, input.size(), marked)); // none flagged
  EXPECT_TRUE(marked.empty());
  flagged[7] = 1;
  ASSERT_TRUE(fps::thin_sheet_vertices(triangles, flagged, input.size(), marked));
  for(std::size_t v = 0; v < input.size(); ++v)
  {
    const fps::Triangle& t = triangles[7];
    EXPECT_EQ(marked[v] != 0, v == t[0] || v == t[1] || v == t[2]) << v;
  }
  // by hand: the sums over the faces without a marked corner
  auto sums_over = [&](const std::function<bool(std::size_t)>& kept) {
    double products = 0, squares = 0;
    for(std::size_t f = 0; f < triangles.size(); ++f)
    {
      if(!kept(f))
        continue;
      const double a = moved[triangles[f][0]].z - input[triangles[f][0]].z;
      const double b = moved[triangles[f][1]].z - input[triangles[f][1]].z;
      const double c = moved[triangles[f][2]].z - input[triangles[f][2]].z;
      products += a * b + b * c + c * a, squares += a * a + b * b + c * c;
    }
    return products / squares;
  };
  auto has_marked_corner = [&](std::size_t f) {
    return marked[triangles[f][0]] || marked[triangles[f][1]] || marked[triangles[f][2]];
  };
  const double all = fps::residual_correlation<CGAL::Sequential_tag>(triangles, moved, anchors, none, normals);
  const double kept =
    fps::residual_correlation<CGAL::Sequential_tag>(triangles, moved, anchors, none, normals, &marked);
  EXPECT_NEAR(all, sums_over([](std::size_t) { return true; }), 1e-12);
  EXPECT_NEAR(kept, sums_over([&](std::size_t f) { return !has_marked_corner(f); }), 1e-12);
  EXPECT_NE(kept, all);
  // more than half of the faces beside a flagged one: every face counts
  std::fill(flagged.begin(), flagged.begin() + std::ptrdiff_t(triangles.size() / 2), 1);
  ASSERT_TRUE(fps::thin_sheet_vertices(triangles, flagged, input.size(), marked));
  EXPECT_EQ(fps::residual_correlation<CGAL::Sequential_tag>(triangles, moved, anchors, none, normals, &marked), all);
}

// The feature tail of doc/algorithm.md, "The curved-surface rerun": its ratio, the
// element of rank floor(0.9 (n - 1)) of the measures of the faces with a normal over the
// element of rank floor((n - 1) / 2), and its rise, the element of rank floor(0.95 (n -
// 1)) over that of rank floor(0.9 (n - 1)), worked out by hand.
TEST(CurvedSurfaceRerun, FeatureTailKnownAnswers)
{
  std::vector<double> values{5, 1, 4, 2, 3};
  EXPECT_EQ(fps::lower_quantile(values, 0.0), 1.0);
  EXPECT_EQ(fps::lower_quantile(values, 0.9), 4.0); // rank floor(0.9 x 4) = 3
  EXPECT_EQ(fps::lower_quantile(values, 1.0), 5.0);
  EXPECT_EQ(fps::lower_median(values), 3.0);
  const fps::Vec3 up{0, 0, 1}, none{0, 0, 0};
  std::vector<double> measures;
  std::vector<fps::Vec3> normals;
  for(int i = 1; i <= 20; ++i) // 1 .. 20: the 95th percentile is 19 (rank 18), the 90th 18 (rank 17), the median 10 (rank 9)
  {
    measures.push_back(i);
    normals.push_back(up);
  }
  EXPECT_DOUBLE_EQ(fps::feature_tail(measures, normals).ratio, 18.0 / 10.0);
  EXPECT_DOUBLE_EQ(fps::feature_tail(measures, normals).rise, 19.0 / 18.0);
  measures.push_back(1000); // a degenerate face's measure is not counted
  normals.push_back(none);
  EXPECT_DOUBLE_EQ(fps::feature_tail(measures, normals).ratio, 18.0 / 10.0);
  EXPECT_DOUBLE_EQ(fps::feature_tail(measures, normals).rise, 19.0 / 18.0);
  // crease faces (4 of 20: more than a tenth) over flat ones: the tail over a zero median is
  // infinite, and the 95th percentile is the 90th
  std::vector<double> creases(20, 0.0);
  creases[0] = creases[5] = creases[10] = creases[15] = 0.5;
  const std::vector<fps::Vec3> ups(20, up);
  EXPECT_EQ(fps::feature_tail(creases, ups).ratio, std::numeric_limits<double>::infinity());
  EXPECT_EQ(fps::feature_tail(creases, ups).rise, 1.0);
  // two crease faces in 20 over faces whose measures are 1 .. 18: the 90th percentile falls
  // on those (18 over the median 10), the 95th on a crease (500 / 18)
  std::vector<double> two_creases(measures.begin(), measures.begin() + 18);
  two_creases.insert(two_creases.end(), {500.0, 500.0});
  EXPECT_DOUBLE_EQ(fps::feature_tail(two_creases, ups).ratio, 18.0 / 10.0);
  EXPECT_DOUBLE_EQ(fps::feature_tail(two_creases, ups).rise, 500.0 / 18.0);
  EXPECT_EQ(fps::feature_tail(std::vector<double>(20, 0.0), ups).ratio, 0.0); // flat
  EXPECT_EQ(fps::feature_tail(std::vector<double>(20, 0.0), ups).rise, 0.0);
  EXPECT_EQ(fps::feature_tail({}, {}).ratio, 0.0); // no face
  EXPECT_EQ(fps::feature_tail({}, {}).rise, 0.0);
}

// Which feature tails read a smoothly curved surface: a ratio between 3 and 12 and a rise
// of at most 100 (doc/algorithm.md, "The curved-surface rerun").
TEST(CurvedSurfaceRerun, ReadsASmoothlyCurvedSurfaceKnownAnswers)
{
  EXPECT_TRUE(fps::reads_a_smoothly_curved_surface({5.0, 2.0}));    // an organic model
  EXPECT_TRUE(fps::reads_a_smoothly_curved_surface({10.0, 14.0}));  // the turbine's blades
  EXPECT_TRUE(fps::reads_a_smoothly_curved_surface({5.0, 100.0}));
  EXPECT_FALSE(fps::reads_a_smoothly_curved_surface({5.0, 101.0})); // a few sharp edges between flat bands
  EXPECT_FALSE(fps::reads_a_smoothly_curved_surface({5.0, std::numeric_limits<double>::infinity()}));
  EXPECT_FALSE(fps::reads_a_smoothly_curved_surface({12.0, 1.5})); // crisp creases
  EXPECT_FALSE(fps::reads_a_smoothly_curved_surface({3.0, 1.5}));  // too coarse for its creases
}

// The feature tail of a result read on evenly spread faces (doc/algorithm.md, "The
// curved-surface rerun"): within the sample size, every face, the same bits as from the
// measures of all; beyond it the faces 0, k, 2k, ... with k the least stride that keeps
// them within it (1000 faces within 300: k = 4, faces 0, 4, ..., 996).
TEST(CurvedSurfaceRerun, SampledFeatureTailReadsEvenlySpreadFaces)
{
  const std::size_t n = 1000;
  fps::Compressed_rows rows;
  std::vector<fps::Vec3> normals(n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> tilt(-0.4, 0.4);
  std::uniform_int_distribution<fps::Index> face(0, fps::Index(n - 1));
  for(std::size_t t = 0; t < n; ++t)
  {
    std::vector<fps::Index> row;
    for(int k = 0; k < 9; ++k)
      row.push_back(face(random));
    rows.push_row(row.begin(), row.end());
    normals[t] = t % 50 == 3 ? fps::Vec3{} : unit_vector(tilt(random), tilt(random), 1.0); // some degenerate
  }
  std::vector<double> measures;
  fps::compute_feature_measures<CGAL::Sequential_tag>(rows, normals, measures);
  const fps::Feature_tail all = fps::feature_tail(measures, normals);
  EXPECT_GT(all.ratio, 1.0);
  EXPECT_GT(all.rise, 1.0);
  for(const fps::Feature_tail& tail : {fps::sampled_feature_tail<CGAL::Sequential_tag>(rows, normals, n),
                                       fps::sampled_feature_tail<CGAL::Parallel_if_available_tag>(rows, normals)})
  {
    EXPECT_EQ(tail.ratio, all.ratio);
    EXPECT_EQ(tail.rise, all.rise);
  }
  std::vector<double> every_fourth_measure;
  std::vector<fps::Vec3> every_fourth_normal;
  for(std::size_t t = 0; t < n; t += 4)
  {
    every_fourth_measure.push_back(measures[t]);
    every_fourth_normal.push_back(normals[t]);
  }
  const fps::Feature_tail sampled = fps::sampled_feature_tail<CGAL::Sequential_tag>(rows, normals, 300);
  const fps::Feature_tail every_fourth = fps::feature_tail(every_fourth_measure, every_fourth_normal);
  EXPECT_EQ(sampled.ratio, every_fourth.ratio);
  EXPECT_EQ(sampled.rise, every_fourth.rise);
  EXPECT_EQ(fps::sampled_feature_tail<CGAL::Sequential_tag>(rows, std::vector<fps::Vec3>{}, 300).ratio, 0.0);
}

// The low-pass candidate (doc/algorithm.md, "The low-pass candidate"): the umbrella
// step by hand on a fan of four triangles around a raised centre (each rim vertex is a
// neighbour of the centre on two of its faces), fixed and face-less vertices keeping
// their values.
TEST(LowPassCandidate, UmbrellaStepKnownAnswers)
{
  Soup fan{{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {5, 5, 5}},
           {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}};
  const Flat_soup flat(fan);
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, flat.positions.size());
  std::vector<unsigned char> is_fixed{0, 0, 1, 0, 0, 0};
  const fps::Umbrella_rings rings = fps::umbrella_rings<CGAL::Sequential_tag>(flat.triangles, vertex_faces, is_fixed);
  std::vector<fps::Vec3> stepped;
  fps::umbrella_step<CGAL::Sequential_tag>(rings, 0.5, flat.positions, stepped);
  EXPECT_DOUBLE_EQ(stepped[0].z, 0.5); // halfway to the rim's mean (0, 0, 0)
  EXPECT_DOUBLE_EQ(stepped[0].x, 0.0);
  // rim vertex 1 (faces 0 and 3): the mean of (centre + 2) / 2 and (centre + 4) / 2
  const fps::Vec3 mean1 = 0.25 * (2.0 * flat.positions[0] + flat.positions[2] + flat.positions[4]);
  const fps::Vec3 expected1 = flat.positions[1] + 0.5 * (mean1 - flat.positions[1]);
  EXPECT_DOUBLE_EQ(stepped[1].x, expected1.x);
  EXPECT_DOUBLE_EQ(stepped[1].y, expected1.y);
  EXPECT_DOUBLE_EQ(stepped[1].z, expected1.z);
  EXPECT_EQ(stepped[2].x, flat.positions[2].x); // fixed
  EXPECT_EQ(stepped[2].y, flat.positions[2].y);
  EXPECT_EQ(stepped[5].z, 5.0); // no face
  // the lambda|mu step is linear: the step of a + 2 b is the step of a plus twice that of b
  std::vector<fps::Vec3> a = flat.positions, b(a.size()), sum(a.size()), buffer;
  for(std::size_t v = 0; v < b.size(); ++v)
    b[v] = fps::Vec3{0.1 * double(v), -0.2, 0.3 * double(v % 2)};
  for(std::size_t v = 0; v < a.size(); ++v)
    sum[v] = a[v] + 2.0 * b[v];
  std::vector<fps::Vec3_pair> together(a.size()), pair_buffer;
  for(std::size_t v = 0; v < a.size(); ++v)
    together[v] = fps::Vec3_pair{a[v], b[v]};
  for(std::vector<fps::Vec3>* values : {&a, &b, &sum})
    fps::low_pass_step<CGAL::Sequential_tag>(rings, *values, buffer);
  for(std::size_t v = 0; v < a.size(); ++v)
    EXPECT_NEAR(fps::length(sum[v] - (a[v] + 2.0 * b[v])), 0.0, 1e-14) << v;
  // two fields stepped together are each stepped as alone, bit for bit
  fps::low_pass_step<CGAL::Sequential_tag>(rings, together, pair_buffer);
  for(std::size_t v = 0; v < a.size(); ++v)
  {
    EXPECT_EQ(together[v].first.x, a[v].x) << v;
    EXPECT_EQ(together[v].first.z, a[v].z) << v;
    EXPECT_EQ(together[v].second.x, b[v].x) << v;
    EXPECT_EQ(together[v].second.y, b[v].y) << v;
  }
  // the rings: the other corners of each face around the vertex, in the order of its faces
  const std::vector<fps::Index> row1(rings.corners.begin() + std::ptrdiff_t(rings.offsets[1]),
                                     rings.corners.begin() + std::ptrdiff_t(rings.offsets[2]));
  EXPECT_EQ(row1, (std::vector<fps::Index>{0, 2, 0, 4}));
  EXPECT_EQ(rings.offsets[1] - rings.offsets[0], 8u); // the centre: 4 faces, 2 corners each
  EXPECT_EQ(rings.weights[0], 0.125);
  EXPECT_EQ(rings.weights[2], 0.0); // fixed
  EXPECT_EQ(rings.weights[5], 0.0); // no face
}

// The filter keeps a plane in its plane (the umbrella of a flat grid is in the grid), and
// the vertex normals are the plane's; probe signs are fixed, +1 or -1, about half each.
TEST(LowPassCandidate, KeepsAPlaneAndProbesWithFixedBalancedSigns)
{
  const Flat_soup flat(grid(10));
  const fps::Compressed_rows vertex_faces = fps::incident_faces(flat.triangles, flat.positions.size());
  std::vector<fps::Vec3> values = flat.positions, buffer;
  const std::vector<unsigned char> free_vertices(values.size(), 0);
  const fps::Umbrella_rings rings =
    fps::umbrella_rings<CGAL::Sequential_tag>(flat.triangles, vertex_faces, free_vertices);
  for(int step = 0; step < 20; ++step)
    fps::low_pass_step<CGAL::Sequential_tag>(rings, values, buffer);
  for(const fps::Vec3& p : values)
    EXPECT_EQ(p.z, 0.0);
  for(const fps::Vec3& n : fps::vertex_normals<CGAL::Sequential_tag>(flat.triangles, vertex_faces, values))
    EXPECT_DOUBLE_EQ(n.z, 1.0);
  double sum = 0;
  const std::vector<signed char> signs = fps::probe_signs(10000);
  ASSERT_EQ(signs.size(), 10000u);
  for(std::size_t v = 0; v < 10000; ++v)
  {
    const double sign = fps::probe_sign(v);
    EXPECT_TRUE(sign == 1.0 || sign == -1.0);
    EXPECT_EQ(sign, fps::probe_sign(v));
    EXPECT_EQ(double(signs[v]), sign);
    sum += sign;
  }
  EXPECT_LT(std::abs(sum), 400.0); // 4 standard deviations of a fair sign's sum
}

// The residuals and scores of a smoothing by hand, on two triangles 012 and 213 sharing
// the edge 12; vertex 3 has no normal (not counted among the vertices, its residual and
// response along its zero normal 0). Residuals along the normals 0.3, -0.1, 0.2 and
// responses 0.25 b(v) along them (df = 0.25 per vertex with a normal).
TEST(LowPassCandidate, SmoothingResidualsAndScoresKnownAnswers)
{
  const fps::Vec3 up{0, 0, 1}, none{};
  const std::vector<fps::Triangle> triangles{{0, 1, 2}, {2, 1, 3}};
  const std::vector<fps::Vec3> normals{up, up, up, none};
  const std::vector<fps::Vec3> input{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<fps::Vec3> result{{0.5, 0, 0.3}, {1, 0, -0.1}, {0, 1, 0.2}, {2, 7, 9}};
  std::vector<fps::Vec3> response(4);
  for(std::size_t v = 0; v < 4; ++v)
    response[v] = (0.25 * fps::probe_sign(v)) * fps::Vec3{0, 0, 1};
  const fps::Smoothing_residuals s =
    fps::smoothing_residuals<CGAL::Sequential_tag>(triangles, input, result, response, normals);
  const double r[4] = {0.3, -0.1, 0.2, 0.0};
  double b[4], q[4]; // probe signs and responses along the normals
  for(std::size_t v = 0; v < 4; ++v)
    b[v] = fps::probe_sign(v), q[v] = v < 3 ? 0.25 * b[v] : 0.0;
  double dirichlet = 0, dirichlet_df = 0;
  for(const fps::Triangle& t : triangles)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const std::size_t a = t[k], c = t[(k + 1) % 3];
      dirichlet += (r[a] - r[c]) * (r[a] - r[c]);
      dirichlet_df += (b[a] - b[c]) * (q[a] - q[c]);
    }
  EXPECT_DOUBLE_EQ(s.residual, 0.09 + 0.01 + 0.04);
  EXPECT_DOUBLE_EQ(s.df, 0.75);
  EXPECT_EQ(s.vertices, 3.0);
  EXPECT_DOUBLE_EQ(s.dirichlet, dirichlet);
  EXPECT_DOUBLE_EQ(s.dirichlet_df, dirichlet_df);
  EXPECT_DOUBLE_EQ(fps::gcv_score(s), (0.14 / 3.0) / ((1 - 0.75 / 3.0) * (1 - 0.75 / 3.0)));
  EXPECT_DOUBLE_EQ(fps::residual_noise_variance(s), 0.14 / (3.0 - 0.75));
  EXPECT_DOUBLE_EQ(fps::normal_error_risk(s, 0.5), dirichlet + 2 * 0.5 * dirichlet_df);
  // the identity (df = n) has no score and reads no variance
  for(std::size_t v = 0; v < 4; ++v)
    response[v] = fps::probe_sign(v) * normals[v];
  const fps::Smoothing_residuals identity =
    fps::smoothing_residuals<CGAL::Sequential_tag>(triangles, input, input, response, normals);
  EXPECT_EQ(fps::gcv_score(identity), std::numeric_limits<double>::infinity());
  EXPECT_EQ(fps::residual_noise_variance(identity), std::numeric_limits<double>::infinity());
  EXPECT_EQ(identity.dirichlet, 0.0);
  // one Residual_fields for several scorings, as least_risk_low_pass() keeps it: the sums
  // of each are those of a scoring on its own
  fps::Residual_fields fields;
  const std::vector<signed char> signs = fps::probe_signs(4);
  auto at = [](const std::vector<fps::Vec3>& field) {
    return [&field](std::size_t v) -> const fps::Vec3& { return field[v]; };
  };
  const fps::Smoothing_residuals first =
    fps::smoothing_residuals_at<CGAL::Sequential_tag>(triangles, input, at(result), at(response), normals, signs, fields);
  const fps::Smoothing_residuals again =
    fps::smoothing_residuals_at<CGAL::Sequential_tag>(triangles, input, at(input), at(response), normals, signs, fields);
  const fps::Smoothing_residuals alone =
    fps::smoothing_residuals<CGAL::Sequential_tag>(triangles, input, result, response, normals);
  for(const auto& [kept, own] : {std::pair{first, alone}, std::pair{again, identity}})
  {
    EXPECT_EQ(kept.residual, own.residual);
    EXPECT_EQ(kept.df, own.df);
    EXPECT_EQ(kept.vertices, own.vertices);
    EXPECT_EQ(kept.dirichlet, own.dirichlet);
    EXPECT_EQ(kept.dirichlet_df, own.dirichlet_df);
  }
}
