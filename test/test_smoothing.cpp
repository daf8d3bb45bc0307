// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole method: its behaviour on noisy planes and cubes, constraints, face
// ranges, genericity over meshes and kernels, degenerate input, the named parameters,
// and a pin of the paper's method against a direct transcription of its equations.

#include "demo_cube.h"
#include "metrics.h"
#include "noise.h"
#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/fit_vertices_to_face_normals.h>
#include <CGAL/boost/graph/properties.h>
#ifdef FPSMOOTH_TEST_OPENMESH
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#endif

#include <gtest/gtest.h>

#include <limits>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace dp = PMP::denoising_parameters;
using namespace test_meshes;

namespace {

Soup soup_of(const fpsmooth::Mesh& mesh)
{
  Soup soup;
  for(auto v : mesh.vertices())
    soup.points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  for(auto f : mesh.faces())
  {
    std::vector<std::size_t> t;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      t.push_back(std::size_t(v));
    soup.triangles.push_back(t);
  }
  return soup;
}

// The paper's cube (Fig. 1) at n x n quads a side with 0.3 median-edge noise.
struct Noisy_cube
{
  fpsmooth::Mesh clean, noisy;
  explicit Noisy_cube(int n = 8, double level = 0.3, unsigned seed = 1)
    : clean(fpsmooth::make_grid_cube(n)), noisy(clean)
  {
    fpsmooth::add_gaussian_noise(noisy, level, fpsmooth::median_edge_length(clean), seed,
                                 fpsmooth::Noise_direction::NORMAL);
  }
};

double normal_error(const fpsmooth::Mesh& reference, const fpsmooth::Mesh& result)
{
  return fpsmooth::compare_meshes(reference, result).mean_normal_angle_degrees;
}

template <typename Mesh>
bool all_finite(const Mesh& mesh)
{
  for(const auto& p : positions(mesh))
    for(double c : p)
      if(!std::isfinite(c))
        return false;
  return true;
}

double rms_height(const std::vector<std::array<double, 3>>& points)
{
  double sum = 0;
  for(const auto& p : points)
    sum += p[2] * p[2];
  return std::sqrt(sum / double(points.size()));
}

// the mean angle in degrees between the face normals and +z
double mean_tilt(const Surface_mesh& mesh)
{
  double sum = 0;
  for(auto f : faces(mesh))
  {
    const auto h = mesh.halfedge(f);
    const Vector n = CGAL::cross_product(mesh.point(mesh.target(h)) - mesh.point(mesh.source(h)),
                                         mesh.point(mesh.target(mesh.next(h))) - mesh.point(mesh.source(h)));
    sum += std::acos(n.z() / std::sqrt(n.squared_length())) * 180 / CGAL_PI;
  }
  return sum / double(mesh.num_faces());
}

} // namespace

TEST(FeaturePreservingSmoothing, NoisyPlaneBecomesFlat)
{
  Soup soup = grid(20);
  perturb(soup, 0.2 / 20, 7, true); // 0.2 edge lengths along the normal
  Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  const double height_before = rms_height(positions(mesh)), tilt_before = mean_tilt(mesh);
  PMP::feature_preserving_smoothing(mesh);
  const double height_after = rms_height(positions(mesh)), tilt_after = mean_tilt(mesh);
  // the normal noise goes (what is left is a gentle low-frequency undulation)
  EXPECT_LT(tilt_after, tilt_before / 8) << tilt_before << " -> " << tilt_after;
  EXPECT_LT(height_after, height_before / 4) << height_before << " -> " << height_after;
}

TEST(FeaturePreservingSmoothing, CubeKeepsItsEdgesWhereTheMeanRoundsThem)
{
  const Noisy_cube cube(12);
  fpsmooth::Mesh feature = cube.noisy, mean = cube.noisy;
  PMP::feature_preserving_smoothing(feature);
  PMP::feature_preserving_smoothing(mean, dp::normal_filter(PMP::Normal_filter::MEAN));
  const double noisy_error = normal_error(cube.clean, cube.noisy);
  const double feature_error = normal_error(cube.clean, feature);
  const double mean_error = normal_error(cube.clean, mean);
  EXPECT_LT(feature_error, 5.0);
  EXPECT_GT(mean_error, 2 * feature_error);
  EXPECT_LT(feature_error, noisy_error / 4);
}

TEST(FeaturePreservingSmoothing, DefaultBeatsTheAngleMedianOnTheCube)
{
  const Noisy_cube cube(16);
  fpsmooth::Mesh feature = cube.noisy, median = cube.noisy;
  PMP::feature_preserving_smoothing(feature);
  PMP::feature_preserving_smoothing(median, dp::normal_filter(PMP::Normal_filter::ANGLE_MEDIAN));
  EXPECT_LT(normal_error(cube.clean, feature), normal_error(cube.clean, median));
}

TEST(FeaturePreservingSmoothing, BilateralFilterKeepsTheCubeEdgesToo)
{
  const Noisy_cube cube(12);
  fpsmooth::Mesh bilateral = cube.noisy, mean = cube.noisy;
  const auto result = PMP::feature_preserving_smoothing(bilateral, dp::normal_filter(PMP::Normal_filter::BILATERAL));
  PMP::feature_preserving_smoothing(mean, dp::normal_filter(PMP::Normal_filter::MEAN));
  EXPECT_GT(result.range_sigma, 0);
  EXPECT_GT(result.spatial_sigma, 0);
  EXPECT_LT(normal_error(cube.clean, bilateral), 5.0);
  EXPECT_GT(normal_error(cube.clean, mean), 2 * normal_error(cube.clean, bilateral));
}

TEST(FeaturePreservingSmoothing, GuidedFilterKeepsTheCubeEdgesBetterThanTheBilateralOne)
{
  const Noisy_cube cube(12);
  fpsmooth::Mesh guided = cube.noisy, bilateral = cube.noisy;
  const auto result = PMP::feature_preserving_smoothing(guided, dp::normal_filter(PMP::Normal_filter::GUIDED));
  PMP::feature_preserving_smoothing(bilateral, dp::normal_filter(PMP::Normal_filter::BILATERAL));
  EXPECT_EQ(result.range_sigma, 0.35); // Zhang et al.'s value
  EXPECT_GT(result.spatial_sigma, 0);
  EXPECT_LT(normal_error(cube.clean, guided), normal_error(cube.clean, bilateral));
}

// The automatic range sigma: 4 times the median of |n(T) - e(T)| over the input's faces,
// recomputed here from the public building blocks.
TEST(FeaturePreservingSmoothing, AutomaticRangeSigmaIsFourMedianNearestNormalDistances)
{
  const Noisy_cube cube(8);
  fpsmooth::Mesh mesh = cube.noisy;
  auto normals = mesh.add_property_map<fpsmooth::Mesh::Face_index, Vector>("f:n").first;
  auto nearest = mesh.add_property_map<fpsmooth::Mesh::Face_index, Vector>("f:e").first;
  PMP::compute_face_normals(mesh, normals);
  PMP::nearest_filter_face_normals(PMP::compute_face_neighborhoods(mesh), normals, nearest);
  std::vector<double> distances;
  for(auto f : faces(mesh))
    distances.push_back(std::sqrt((normals[f] - nearest[f]).squared_length()));
  std::sort(distances.begin(), distances.end());
  const double expected = 4 * distances[(distances.size() - 1) / 2];
  const auto result = PMP::feature_preserving_smoothing(mesh, dp::normal_filter(PMP::Normal_filter::BILATERAL));
  EXPECT_NEAR(result.range_sigma, expected, 1e-12);
  fpsmooth::Mesh given = cube.noisy;
  const auto fixed = PMP::feature_preserving_smoothing(
    given, dp::normal_filter(PMP::Normal_filter::BILATERAL).range_sigma(0.3).spatial_sigma(0.2));
  EXPECT_EQ(fixed.range_sigma, 0.3);
  EXPECT_EQ(fixed.spatial_sigma, 0.2);
}

// normal_filter_iterations(2): the second pass filters what the first one left, then one
// vertex update; the same as the building blocks called in that order.
TEST(FeaturePreservingSmoothing, TwoNormalPassesFilterTheFilteredNormals)
{
  const Noisy_cube cube(6);
  fpsmooth::Mesh library = cube.noisy, blocks = cube.noisy;
  PMP::feature_preserving_smoothing(
    library,
    dp::normal_filter(PMP::Normal_filter::MEAN).normal_filter_iterations(2).tangential_smoothing(0.0).fold_untangling(0.0).number_of_iterations(1));
  auto normals = blocks.add_property_map<fpsmooth::Mesh::Face_index, Vector>("f:n").first;
  auto once = blocks.add_property_map<fpsmooth::Mesh::Face_index, Vector>("f:1").first;
  auto twice = blocks.add_property_map<fpsmooth::Mesh::Face_index, Vector>("f:2").first;
  PMP::compute_face_normals(blocks, normals);
  const auto n = PMP::compute_face_neighborhoods(blocks);
  PMP::mean_filter_face_normals(blocks, n, normals, once);
  PMP::mean_filter_face_normals(blocks, n, once, twice);
  PMP::fit_vertices_to_face_normals(blocks, twice);
  const auto a = positions(library), b = positions(blocks);
  for(std::size_t v = 0; v < a.size(); ++v)
    for(int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[v][c], b[v][c], 1e-12) << "vertex " << v;
  EXPECT_EQ(PMP::default_normal_filter_iterations(PMP::Normal_filter::FEATURE_WEIGHTED), 2u);
  EXPECT_EQ(PMP::default_normal_filter_iterations(PMP::Normal_filter::BILATERAL), 1u);
  EXPECT_EQ(PMP::default_normal_filter_iterations(PMP::Normal_filter::GUIDED), 1u);
  EXPECT_EQ(PMP::default_vertex_update_iterations(PMP::Normal_filter::GUIDED), 10u);
  EXPECT_EQ(PMP::default_vertex_update_iterations(PMP::Normal_filter::FEATURE_WEIGHTED), 1u);
}

// Noise in random directions has a tangential part that the paper's vertex update, which
// moves vertices along normals only, keeps; the tangential smoothing, 0.02 by default,
// removes it.
TEST(FeaturePreservingSmoothing, TangentialSmoothingHelpsAgainstNoiseInRandomDirections)
{
  const fpsmooth::Mesh clean = fpsmooth::make_grid_cube(16);
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.3, fpsmooth::median_edge_length(clean), 3, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh plain = noisy, given = noisy, zero = noisy, tangential = noisy;
  PMP::feature_preserving_smoothing(plain);
  PMP::feature_preserving_smoothing(given, dp::tangential_smoothing(0.02));
  EXPECT_EQ(positions(given), positions(plain)); // the default, bit for bit
  // the relaxation alone, without the fold untangling
  PMP::feature_preserving_smoothing(zero, dp::tangential_smoothing(0.0).fold_untangling(0.0));
  PMP::feature_preserving_smoothing(tangential, dp::tangential_smoothing(0.02).fold_untangling(0.0));
  EXPECT_LT(normal_error(clean, tangential), 0.8 * normal_error(clean, zero))
    << normal_error(clean, zero) << " -> " << normal_error(clean, tangential);
  EXPECT_TRUE(all_finite(tangential));
}

// Noise in random directions turns triangles over; the fold untangling of the default
// call (0.25) turns most back and lowers the error. (Measured on this cube, seeds 1 to 4:
// at 0.3 and 0.45 median edge lengths it lowers the error in every seed, at 0.6 in two
// of four with the near mean, in all four with the nearest normal; over the benchmark's
// noise in random directions in every case, doc/results.md.)
TEST(FeaturePreservingSmoothing, FoldUntanglingHelpsAgainstNoiseInRandomDirections)
{
  const fpsmooth::Mesh clean = fpsmooth::make_grid_cube(16);
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.45, fpsmooth::median_edge_length(clean), 1, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh plain = noisy, none = noisy;
  PMP::feature_preserving_smoothing(plain);
  PMP::feature_preserving_smoothing(none, dp::fold_untangling(0.0));
  auto folded = [&](const fpsmooth::Mesh& m) { return folded_faces(clean, m); };
  EXPECT_GT(folded(noisy), 0u);
  EXPECT_LT(folded(plain), folded(none)) << folded(none) << " -> " << folded(plain);
  EXPECT_LT(normal_error(clean, plain), normal_error(clean, none))
    << normal_error(clean, none) << " -> " << normal_error(clean, plain);
  EXPECT_TRUE(all_finite(plain));
}

TEST(FeaturePreservingSmoothing, ConstrainedVerticesStayPut)
{
  const Noisy_cube cube(6);
  fpsmooth::Mesh mesh = cube.noisy;
  auto fixed = mesh.add_property_map<fpsmooth::Mesh::Vertex_index, bool>("v:fixed", false).first;
  std::size_t k = 0;
  for(auto v : mesh.vertices())
    fixed[v] = (k++ % 3 == 0);
  PMP::feature_preserving_smoothing(mesh, CGAL::parameters::vertex_is_constrained_map(fixed));
  std::size_t moved = 0;
  for(auto v : mesh.vertices())
  {
    if(fixed[v])
      EXPECT_EQ(mesh.point(v), cube.noisy.point(v));
    else
      moved += (mesh.point(v) != cube.noisy.point(v));
  }
  EXPECT_GT(moved, mesh.num_vertices() / 2);
}

TEST(FeaturePreservingSmoothing, FaceRangeMovesOnlyVerticesInsideIt)
{
  const Noisy_cube cube(6);
  fpsmooth::Mesh mesh = cube.noisy;
  std::vector<fpsmooth::Mesh::Face_index> half;
  std::set<fpsmooth::Mesh::Vertex_index> inside;
  for(auto f : mesh.faces())
    if(std::size_t(f) < mesh.num_faces() / 2)
      half.push_back(f);
  PMP::feature_preserving_smoothing(half, mesh);
  std::set<fpsmooth::Mesh::Face_index> in_range(half.begin(), half.end());
  std::size_t moved = 0;
  for(auto v : mesh.vertices())
  {
    bool all_inside = true;
    for(auto f : faces_around_target(mesh.halfedge(v), mesh))
      all_inside = all_inside && in_range.count(f);
    if(!all_inside)
      EXPECT_EQ(mesh.point(v), cube.noisy.point(v));
    else
      moved += mesh.point(v) != cube.noisy.point(v);
  }
  EXPECT_GT(moved, 0u);
}

// Smooths the same noisy cube held in two mesh types and expects the same positions.
template <typename MeshA, typename MeshB>
void expect_identical_results()
{
  const Noisy_cube cube(6);
  const Soup soup = soup_of(cube.noisy);
  MeshA a = to_mesh<MeshA>(soup);
  MeshB b = to_mesh<MeshB>(soup);
  PMP::feature_preserving_smoothing(a);
  PMP::feature_preserving_smoothing(b);
  EXPECT_EQ(positions(a), positions(b));
}

TEST(FeaturePreservingSmoothing, SurfaceMeshAndPolyhedronGiveIdenticalResults)
{
  expect_identical_results<Surface_mesh, Polyhedron>();
}

#ifdef FPSMOOTH_TEST_OPENMESH
// OpenMesh through CGAL's graph traits for it; double points, so that nothing is rounded
struct Double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Open_trimesh = OpenMesh::TriMesh_ArrayKernelT<Double_traits>;

// The vertex points of an Open_trimesh as Epick points, read and written in double
// precision (CGAL's own point map for OpenMesh rounds every point it writes to float).
struct Open_trimesh_point_map
{
  using key_type = boost::graph_traits<Open_trimesh>::vertex_descriptor;
  using value_type = Point;
  using reference = Point;
  using category = boost::read_write_property_map_tag;
  Open_trimesh* mesh;
  friend Point get(const Open_trimesh_point_map& map, key_type v)
  {
    const OpenMesh::Vec3d& p = map.mesh->point(v);
    return Point(p[0], p[1], p[2]);
  }
  friend void put(const Open_trimesh_point_map& map, key_type v, const Point& p)
  {
    map.mesh->set_point(v, OpenMesh::Vec3d(p.x(), p.y(), p.z()));
  }
};

TEST(FeaturePreservingSmoothing, OpenMeshTriMeshGivesTheSurfaceMeshResult)
{
  const Noisy_cube cube(6);
  Open_trimesh open_mesh = to_mesh<Open_trimesh>(soup_of(cube.noisy)); // points rounded to float
  Soup rounded = soup_of(cube.noisy);
  rounded.points = positions(open_mesh);
  Surface_mesh surface_mesh = to_mesh<Surface_mesh>(rounded);
  PMP::feature_preserving_smoothing(surface_mesh);
  // with a double-precision point map: the very same result
  Open_trimesh exact = open_mesh;
  PMP::feature_preserving_smoothing(exact, CGAL::parameters::vertex_point_map(Open_trimesh_point_map{&exact}));
  EXPECT_EQ(positions(exact), positions(surface_mesh));
  // with CGAL's point map for OpenMesh, which stores every new position as floats
  PMP::feature_preserving_smoothing(open_mesh);
  const auto expected = positions(surface_mesh), found = positions(open_mesh);
  for(std::size_t i = 0; i < expected.size(); ++i)
    for(int k = 0; k < 3; ++k)
      EXPECT_NEAR(found[i][k], expected[i][k], 1e-6);
}
TEST(FeaturePreservingSmoothing, OpenMeshTriMeshParallelAndConstrained)
{
  const Noisy_cube cube(6);
  Open_trimesh sequential = to_mesh<Open_trimesh>(soup_of(cube.noisy));
  Open_trimesh parallel = sequential;
  using vertex_descriptor = boost::graph_traits<Open_trimesh>::vertex_descriptor;
  const vertex_descriptor first = *vertices(sequential).begin();
  const std::set<vertex_descriptor> constrained{first};
  const auto fixed = CGAL::make_boolean_property_map(constrained);
  const auto before = get(CGAL::vertex_point, sequential, first);
  PMP::feature_preserving_smoothing(sequential, CGAL::parameters::vertex_is_constrained_map(fixed));
  PMP::feature_preserving_smoothing<CGAL::Parallel_if_available_tag>(
    parallel, CGAL::parameters::vertex_is_constrained_map(fixed));
  EXPECT_EQ(positions(sequential), positions(parallel));
  EXPECT_EQ(get(CGAL::vertex_point, sequential, first), before);
  EXPECT_NE(positions(sequential), positions(to_mesh<Open_trimesh>(soup_of(cube.noisy))));
}
#endif

TEST(FeaturePreservingSmoothing, SimpleCartesianGivesTheSameResultAsEpick)
{
  expect_identical_results<Surface_mesh, CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>>();
}

TEST(FeaturePreservingSmoothing, ParallelEqualsSequentialBitForBit)
{
  // 27 648 faces: several of TBB's ranges, even for the feature-weighted filter's
  // ranges of blocks of faces
  const Noisy_cube cube(48);
  for(auto filter : {PMP::Normal_filter::FEATURE_WEIGHTED, PMP::Normal_filter::ANGLE_MEDIAN,
                     PMP::Normal_filter::BILATERAL, PMP::Normal_filter::GUIDED})
  {
    fpsmooth::Mesh sequential = cube.noisy, parallel = cube.noisy;
    PMP::feature_preserving_smoothing<CGAL::Sequential_tag>(sequential, dp::normal_filter(filter));
    PMP::feature_preserving_smoothing<CGAL::Parallel_if_available_tag>(parallel, dp::normal_filter(filter));
    EXPECT_EQ(positions(sequential), positions(parallel));
  }
}

// The faces are renumbered along a curve through their centroids before smoothing
// (locality.h), so the order the faces come in changes nothing but rounding.
TEST(FeaturePreservingSmoothing, TheOrderOfTheFacesDoesNotMatter)
{
  Soup soup = cube_corner(12);
  perturb(soup, 0.01, 5, false);
  Soup shuffled = soup;
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), std::mt19937(9));
  Surface_mesh mesh = to_mesh<Surface_mesh>(soup), other = to_mesh<Surface_mesh>(shuffled);
  PMP::feature_preserving_smoothing(mesh);
  PMP::feature_preserving_smoothing(other);
  const auto a = positions(mesh), b = positions(other);
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t v = 0; v < a.size(); ++v)
    for(int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[v][c], b[v][c], 1e-12) << v;
}

TEST(FeaturePreservingSmoothing, DegenerateTrianglesAndBordersGiveFiniteOutput)
{
  Soup soup = grid(6);
  perturb(soup, 0.02, 3, false);
  // collapse one triangle to a point and another to a segment
  soup.points[soup.triangles[10][1]] = soup.points[soup.triangles[10][0]];
  soup.points[soup.triangles[30][2]] = soup.points[soup.triangles[30][0]];
  soup.points[soup.triangles[30][1]] = soup.points[soup.triangles[30][0]];
  Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  for(auto filter : {PMP::Normal_filter::FEATURE_WEIGHTED, PMP::Normal_filter::MEAN,
                     PMP::Normal_filter::ANGLE_MEDIAN, PMP::Normal_filter::NEAREST, PMP::Normal_filter::BILATERAL,
                     PMP::Normal_filter::GUIDED})
  {
    Surface_mesh copy = mesh;
    PMP::feature_preserving_smoothing(copy, dp::normal_filter(filter));
    EXPECT_TRUE(all_finite(copy));
    EXPECT_EQ(copy.num_vertices(), mesh.num_vertices());
  }
}

TEST(FeaturePreservingSmoothing, SingleTriangleAndEmptyMeshAreHarmless)
{
  Surface_mesh triangle = to_mesh<Surface_mesh>(Soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}});
  PMP::feature_preserving_smoothing(triangle);
  EXPECT_EQ(positions(triangle), (std::vector<std::array<double, 3>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  Surface_mesh empty;
  const auto result = PMP::feature_preserving_smoothing(empty);
  EXPECT_EQ(result.sigma, 0.0);
}

TEST(NamedParameters, CgalPackInANamedVariableSelectsTheWholeMeshOverload)
{
  const Noisy_cube cube(4);
  fpsmooth::Mesh mesh = cube.noisy;
  auto constrained = mesh.add_property_map<fpsmooth::Mesh::Edge_index, bool>("e:c", false).first;
  auto np = CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(constrained);
  const auto result = PMP::feature_preserving_smoothing(mesh, np);
  EXPECT_EQ(result.iterations, 3u);
}

TEST(NamedParameters, PackageAndCgalParametersChainBothWays)
{
  const Noisy_cube cube(4);
  fpsmooth::Mesh a = cube.noisy, b = cube.noisy;
  auto ra = PMP::feature_preserving_smoothing(a, dp::sigma(0.02).number_of_iterations(4).vertex_update_iterations(2));
  auto rb = PMP::feature_preserving_smoothing(
    b, dp::combine(CGAL::parameters::number_of_iterations(4), dp::vertex_update_iterations(2), dp::sigma(0.02)));
  EXPECT_EQ(ra.iterations, 4u);
  EXPECT_EQ(ra.sigma, 0.02);
  EXPECT_EQ(rb.sigma, 0.02);
  EXPECT_EQ(positions(a), positions(b));
}

TEST(NamedParameters, FeatureMeasureMapReceivesLargeValuesAtEdges)
{
  const fpsmooth::Mesh cube = fpsmooth::make_grid_cube(4);
  fpsmooth::Mesh mesh = cube;
  auto s = mesh.add_property_map<fpsmooth::Mesh::Face_index, double>("f:s", -1).first;
  PMP::feature_preserving_smoothing(mesh, dp::face_feature_measure_map(s).number_of_iterations(1));
  double flat = 0, edge = 0;
  for(auto f : mesh.faces())
  {
    bool touches_edge = false;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
    {
      const auto& p = cube.point(v);
      int on_sides = 0;
      for(double c : {p.x(), p.y(), p.z()})
        on_sides += (c == 0 || c == 1);
      touches_edge = touches_edge || on_sides >= 2;
    }
    (touches_edge ? edge : flat) = std::max(touches_edge ? edge : flat, s[f]);
    EXPECT_GE(s[f], 0.0);
  }
  EXPECT_EQ(flat, 0.0);
  EXPECT_GT(edge, 0.1);
}

TEST(NamedParameters, ToleranceAndCallbackStopEarly)
{
  const Noisy_cube cube(6);
  fpsmooth::Mesh mesh = cube.noisy;
  const auto converged = PMP::feature_preserving_smoothing(mesh, dp::convergence_tolerance(1e-2).number_of_iterations(500));
  EXPECT_LT(converged.iterations, 500u);
  EXPECT_GT(converged.iterations, 1u);

  fpsmooth::Mesh other = cube.noisy;
  int calls = 0;
  const std::function<bool(double)> stop_after_two = [&](double) { return ++calls < 2; };
  const auto stopped = PMP::feature_preserving_smoothing(other, dp::callback(stop_after_two));
  EXPECT_EQ(stopped.iterations, 2u);
  EXPECT_EQ(calls, 2);
}

// ---------------------------------------------------------------------------------
// The paper's method, pinned: a direct transcription of eqs. 1-11 and section 3 with
// CGAL vectors, brute-force neighbourhoods and no shared code, against the library.
namespace {

struct Reference_paper_method
{
  std::vector<Vector> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::vector<std::size_t>> ring; // N(T) \ {T}: faces sharing a vertex

  explicit Reference_paper_method(const Soup& soup)
  {
    for(const auto& p : soup.points)
      points.emplace_back(p[0], p[1], p[2]);
    for(const auto& t : soup.triangles)
      faces.push_back({t[0], t[1], t[2]});
    ring.resize(faces.size());
    for(std::size_t i = 0; i < faces.size(); ++i)
      for(std::size_t j = 0; j < faces.size(); ++j)
        if(i != j && shares_vertex(faces[i], faces[j]))
          ring[i].push_back(j);
  }

  static bool shares_vertex(const std::array<std::size_t, 3>& a, const std::array<std::size_t, 3>& b)
  {
    for(auto u : a)
      for(auto v : b)
        if(u == v)
          return true;
    return false;
  }

  Vector cross2(std::size_t t) const // twice the area vector
  {
    const auto& f = faces[t];
    return CGAL::cross_product(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
  }
  static Vector normalize(const Vector& v) { return v / std::sqrt(v.squared_length()); }

  // one iteration with the given sigma (or the automatic one when sigma < 0); returns
  // the sigma used
  double iterate(double sigma)
  {
    const std::size_t F = faces.size();
    std::vector<Vector> n(F);
    std::vector<double> area(F);
    for(std::size_t t = 0; t < F; ++t)
    {
      n[t] = normalize(cross2(t));
      area[t] = std::sqrt(cross2(t).squared_length()) / 2;
    }
    std::vector<double> s(F);
    std::vector<Vector> m(F), e(F);
    for(std::size_t i = 0; i < F; ++i)
    {
      Vector sum = area[i] * n[i]; // eq. 2 with T in N(T), w = 1
      for(auto j : ring[i])
        sum = sum + area[j] * n[j];
      m[i] = normalize(sum); // eq. 3
      double best = 1e300;
      std::vector<double> d;
      for(auto j : ring[i])
      {
        const double dist = std::sqrt((n[j] - n[i]).squared_length());
        d.push_back(dist);
        if(dist < best) // eq. 9
        {
          best = dist;
          e[i] = n[j];
        }
      }
      std::vector<double> sorted = d;
      std::sort(sorted.begin(), sorted.end());
      const double med = sorted[(sorted.size() + 1) / 2 - 1]; // eq. 8: x_((N+1)/2)
      double var = 0;
      for(double x : d)
        var += (x - med) * (x - med);
      s[i] = var / d.size(); // eq. 7
    }
    if(sigma < 0)
    {
      std::vector<double> sorted = s;
      std::sort(sorted.begin(), sorted.end());
      sigma = 0.75 * sorted[(sorted.size() + 1) / 2 - 1];
    }
    std::vector<Vector> target(F);
    for(std::size_t i = 0; i < F; ++i)
    {
      const double W = std::exp(-s[i] * s[i] / (2 * sigma * sigma)); // eq. 11
      target[i] = normalize(W * m[i] + (1 - W) * e[i]);               // eq. 10
    }
    std::vector<Vector> moved = points;
    for(std::size_t p = 0; p < points.size(); ++p)
    {
      Vector sum = CGAL::NULL_VECTOR;
      double total = 0;
      for(std::size_t t = 0; t < F; ++t)
        for(auto v : faces[t])
          if(v == p)
          {
            const Vector C = (points[faces[t][0]] + points[faces[t][1]] + points[faces[t][2]]) / 3; // eq. 6
            sum = sum + (area[t] * ((C - points[p]) * target[t])) * target[t];                    // eq. 5
            total += area[t];
          }
      moved[p] = points[p] + sum / total; // eq. 4
    }
    points = moved;
    return sigma;
  }
};

} // namespace

TEST(PaperMethodPin, LibraryMatchesTheTranscribedEquations)
{
  // the paper's method: the feature-weighted filter, one normal pass per vertex update
  const auto paper_method = dp::normal_filter(PMP::Normal_filter::FEATURE_WEIGHTED)
                              .normal_filter_iterations(1)
                              .tangential_smoothing(0.0)
                              .fold_untangling(0.0)
                              .near_mean(false)
                              .vertex_area_exponent(1.0)
                              .displacement_bound(std::numeric_limits<double>::infinity());
  const Noisy_cube cube(4, 0.3, 5);
  const Soup soup = soup_of(cube.noisy);
  for(double given_sigma : {-1.0, 0.05})
  {
    Reference_paper_method reference(soup);
    double sigma = given_sigma;
    for(int it = 0; it < 5; ++it)
      sigma = reference.iterate(sigma);

    Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    const auto result = given_sigma < 0
                          ? PMP::feature_preserving_smoothing(mesh, paper_method.number_of_iterations(5))
                          : PMP::feature_preserving_smoothing(mesh, paper_method.number_of_iterations(5).sigma(given_sigma));
    EXPECT_NEAR(result.sigma, sigma, 1e-12 * sigma);
    const auto library = positions(mesh);
    for(std::size_t p = 0; p < library.size(); ++p)
      for(int c = 0; c < 3; ++c)
        EXPECT_NEAR(library[p][c], reference.points[p][c], 1e-12) << "vertex " << p;
  }
}
