// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Do no harm (doc/algorithm.md): the noise level estimated from the input, and the
// displacement bound that follows from it. A mesh without noise comes back as it went in;
// no vertex moves farther than the bound.

#include "demo_cube.h"
#include "mesh_io.h"
#include "metrics.h"
#include "noise.h"
#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/low_pass_filter.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/volume_restoration.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/working_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace dp = PMP::denoising_parameters;
using namespace test_meshes;

namespace {

double largest_move(const fpsmooth::Mesh& before, const fpsmooth::Mesh& after)
{
  double largest = 0;
  for(auto v : before.vertices())
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(before.point(v), after.point(v))));
  return largest;
}

// The root mean square distance between the vertices of `before` and `after`.
double rms_move(const fpsmooth::Mesh& before, const fpsmooth::Mesh& after)
{
  double sum = 0;
  for(auto v : before.vertices())
    sum += CGAL::squared_distance(before.point(v), after.point(v));
  return std::sqrt(sum / double(before.number_of_vertices()));
}

// `clean` with Gaussian noise of `level` times `unit` in `direction`.
fpsmooth::Mesh with_noise(const fpsmooth::Mesh& clean, double level, double unit, unsigned seed,
                          fpsmooth::Noise_direction direction)
{
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, level, unit, seed, direction);
  return noisy;
}

// The data mesh `name` and a copy with `level` mean edge lengths of noise in `direction`
// (seed 1).
std::pair<fpsmooth::Mesh, fpsmooth::Mesh> data_mesh_and_noisy_copy(const std::string& name, double level,
                                                                   fpsmooth::Noise_direction direction)
{
  fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/" + name);
  fpsmooth::Mesh noisy = with_noise(clean, level, fpsmooth::mean_edge_length(clean), 1, direction);
  return {std::move(clean), std::move(noisy)};
}

fpsmooth::Mesh noisy_grid_cube(double level, unsigned seed = 1)
{
  fpsmooth::Mesh mesh = fpsmooth::make_grid_cube(16);
  fpsmooth::add_gaussian_noise(mesh, level, fpsmooth::median_edge_length(mesh), seed,
                               fpsmooth::Noise_direction::NORMAL);
  return mesh;
}

void expect_returned_unchanged(const fpsmooth::Mesh& clean, const std::string& name)
{
  fpsmooth::Mesh mesh = clean;
  const auto result = PMP::feature_preserving_smoothing(mesh);
  EXPECT_EQ(result.noise_level, 0.0) << name;
  EXPECT_EQ(result.iterations, 0u) << name;
  EXPECT_EQ(largest_move(clean, mesh), 0.0) << name;
}

} // namespace

TEST(DoNoHarm, CleanCadMeshesComeBackAsTheyWentIn)
{
  expect_returned_unchanged(fpsmooth::make_grid_cube(16), "grid cube");
  expect_returned_unchanged(to_mesh<fpsmooth::Mesh>(cube_corner(6)), "cube corner");
  // every face among features only: nothing tells noise from shape
  expect_returned_unchanged(to_mesh<fpsmooth::Mesh>(tetrahedron()), "tetrahedron");
  for(const char* name : {"cube.off", "tetrahedron.off", "joint.off"})
    expect_returned_unchanged(fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/" + name), name);
}

TEST(DoNoHarm, TheEstimateReadsTheLevelOfGaussianNoise)
{
  // noise of s median edge lengths along the normals reads as s (within 30%), on seeds 1 to 3
  for(double level : {0.05, 0.1, 0.3})
    for(unsigned seed : {1u, 2u, 3u})
    {
      fpsmooth::Mesh mesh = noisy_grid_cube(level, seed);
      const double edge = fpsmooth::median_edge_length(mesh);
      // the bounds as they follow from the input's estimate, before the residual-noise correction
      const auto result =
        PMP::feature_preserving_smoothing(mesh, dp::number_of_iterations(1).residual_noise_correction(0u));
      EXPECT_GT(result.noise_level, 0.7 * level * edge) << level << " " << seed;
      EXPECT_LT(result.noise_level, 1.3 * level * edge) << level << " " << seed;
      EXPECT_DOUBLE_EQ(result.displacement_bound, 4.0 * result.noise_level);
      EXPECT_DOUBLE_EQ(result.rms_displacement_bound, 1.5 * result.noise_level);
    }
}

TEST(DoNoHarm, NoVertexMovesFartherThanTheBound)
{
  const fpsmooth::Mesh noisy = noisy_grid_cube(0.3);
  fpsmooth::Mesh automatic = noisy, given = noisy, unbounded = noisy;
  // the bounds counting every move (the grid cube's corners fold faces, whose untangling
  // moves they otherwise leave out: TheBoundsLeaveTheFoldUntanglingsMovesOut)
  const auto counted = dp::count_untangling_in_bounds(true);
  const auto result = PMP::feature_preserving_smoothing(automatic, counted);
  EXPECT_GT(result.iterations, 0u);
  EXPECT_LE(largest_move(noisy, automatic), result.displacement_bound * (1 + 1e-12));
  EXPECT_GT(largest_move(noisy, automatic), 0.5 * result.displacement_bound); // it moved, up to near the bound

  const double bound = 0.25 * result.displacement_bound;
  const auto given_result =
    PMP::feature_preserving_smoothing(given, dp::displacement_bound(bound).count_untangling_in_bounds(true));
  EXPECT_EQ(given_result.displacement_bound, bound);
  EXPECT_EQ(given_result.noise_level, 0.0); // not estimated when given
  EXPECT_LE(largest_move(noisy, given), bound * (1 + 1e-12));

  PMP::feature_preserving_smoothing(unbounded, dp::displacement_bound(std::numeric_limits<double>::infinity()));
  EXPECT_GT(largest_move(noisy, unbounded), result.displacement_bound);
}

// The fold untangling turns triangles back in the tangent plane, which does not move the
// surface: the bounds leave those moves out (their sum per vertex held within the vertex
// bound), so a vertex ends at most twice the bound from its input position; counted in,
// the untangling stops with the bound before the folds are gone, and more faces stay
// folded. Without folded faces both are the same, bit for bit.
TEST(DoNoHarm, TheBoundsLeaveTheFoldUntanglingsMovesOut)
{
  const fpsmooth::Mesh clean = fpsmooth::make_grid_cube(16);
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.8, fpsmooth::median_edge_length(clean), 5, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh left_out = noisy, counted = noisy;
  const auto result = PMP::feature_preserving_smoothing(left_out);
  const auto counted_result = PMP::feature_preserving_smoothing(counted, dp::count_untangling_in_bounds(true));
  ASSERT_GT(result.folded_faces, 0u);
  EXPECT_EQ(result.displacement_bound, counted_result.displacement_bound);
  EXPECT_LE(largest_move(noisy, counted), counted_result.displacement_bound * (1 + 1e-12));
  EXPECT_LE(largest_move(noisy, left_out), 2 * result.displacement_bound * (1 + 1e-12));
  auto folded = [&](const fpsmooth::Mesh& m) { return folded_faces(clean, m); };
  EXPECT_LT(folded(left_out), folded(counted)) << folded(counted) << " -> " << folded(left_out);

  const fpsmooth::Mesh unfolded = noisy_grid_cube(0.1);
  fpsmooth::Mesh plain = unfolded, counted_plain = unfolded;
  ASSERT_EQ(PMP::feature_preserving_smoothing(plain).folded_faces, 0u);
  PMP::feature_preserving_smoothing(counted_plain, dp::count_untangling_in_bounds(true));
  EXPECT_EQ(positions(plain), positions(counted_plain));
}

// The residual-noise correction lowers the root mean square bound below the one the loop
// ran with and scales the result towards the input positions, the untangling sums with
// it: every vertex's displacement from its input is the uncorrected one times a single
// factor, folded faces or not (scaled towards p0 + u instead, the vertices that untangled
// folds would keep their untangling moves whole).
TEST(DoNoHarm, TheResidualNoiseCorrectionScalesTheUntanglingMovesToo)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/bunny00.off");
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.2, fpsmooth::median_edge_length(clean), 1, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh corrected = noisy, uncorrected = noisy;
  // the loop's result, not the low-pass candidate's, with the bound as estimated (the
  // white-residual bound raise lets this loop run on to the correlation stop)
  // (and the volume restoration's offset left out: it is not a scaling)
  const auto result = PMP::feature_preserving_smoothing(
    corrected, dp::residual_noise_correction(1u).curved_surface_low_pass(false).white_residual_bound_raise(false)
                 .volume_restoration(false));
  const auto plain = PMP::feature_preserving_smoothing(
    uncorrected, dp::residual_noise_correction(0u).curved_surface_low_pass(false).white_residual_bound_raise(false)
                   .volume_restoration(false));
  ASSERT_GT(plain.folded_faces, 0u);
  ASSERT_LT(result.rms_displacement_bound, plain.rms_displacement_bound);
  const double factor = rms_move(noisy, corrected) / rms_move(noisy, uncorrected);
  ASSERT_LT(factor, 0.99);
  const auto input = positions(noisy), ends = positions(corrected), loop_ends = positions(uncorrected);
  double largest_deviation = 0;
  for(std::size_t v = 0; v < input.size(); ++v)
    for(int i = 0; i < 3; ++i)
      largest_deviation = std::max(
        largest_deviation, std::abs(ends[v][i] - (input[v][i] + factor * (loop_ends[v][i] - input[v][i]))));
  EXPECT_LT(largest_deviation, 1e-6 * fpsmooth::median_edge_length(clean)) << "factor " << factor;
}

// rms_bound_along_normals: the automatic root mean square bound against the moves along
// the normals, which is what the noise estimate reads. Under noise in random directions
// the loop then also evens out the tangential part before the bound stops it: less error
// than with the moves measured as distances, the same bound, and the distances from the
// input larger than the bound.
TEST(DoNoHarm, TheRmsBoundAlongTheNormalsLetsTheLoopEvenOutTangentialNoise)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/bunny00.off");
  const fpsmooth::Mesh noisy =
    with_noise(clean, 0.3, fpsmooth::median_edge_length(clean), 1, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh as_distances = noisy, along_normals = noisy;
  // both with the bounds as estimated: the white-residual bound raise lets the loop along
  // the normals run on to the correlation stop under this noise
  const auto distances = PMP::feature_preserving_smoothing(
    as_distances, dp::rms_bound_along_normals(false).white_residual_bound_raise(false));
  const auto along = PMP::feature_preserving_smoothing(along_normals, dp::white_residual_bound_raise(false));
  EXPECT_EQ(along.noise_level, distances.noise_level);
  EXPECT_GT(along.iterations, distances.iterations);
  EXPECT_GT(rms_move(noisy, along_normals), along.rms_displacement_bound);
  const double error = fpsmooth::compare_meshes(clean, along_normals).mean_normal_angle_degrees;
  const double error_as_distances = fpsmooth::compare_meshes(clean, as_distances).mean_normal_angle_degrees;
  // 3.96 against 4.38 degrees (with the vertex update's A^(3/4) weights; 0.9 times before)
  EXPECT_LT(error, 0.93 * error_as_distances) << error << " against " << error_as_distances;
}

// A border vertex's tangential move changes the shape, so the bound along the normals
// counts its whole move (doc/algorithm.md, "Along the normals"). CGAL's clean patch-13
// is a nearly flat open patch, a third of its vertices on its rim: measured along the
// normals alone, the rim slid inwards by 1.2% of the diagonal; with the whole moves of
// the rim the patch stays within the goal of do no harm.
TEST(DoNoHarm, TheRmsBoundAlongTheNormalsCountsTheBorderVerticesWholeMoves)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/patch-13.off");
  fpsmooth::Mesh mesh = clean;
  const auto result = PMP::feature_preserving_smoothing(mesh);
  EXPECT_GT(result.noise_level, 0.0);
  const fpsmooth::Comparison change = fpsmooth::compare_meshes(clean, mesh);
  EXPECT_LE(change.hausdorff_per_diagonal, 0.001);
  EXPECT_LE(change.mean_normal_angle_degrees, 0.5);
}

// The residual correlation stop (doc/algorithm.md): on a coarse organic mesh the loop
// stops at the first iteration whose residual correlation reaches 0, long before the root
// mean square bound, with less error than it has when it runs on; on a regular CAD mesh,
// whose residual stays negative, the stop changes nothing.
TEST(ResidualCorrelationStop, StopsACurvedMeshOnceTheResidualIsWhite)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.2, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh stopped = noisy, run_on = noisy, one_fewer = noisy;
  const auto no_rerun = dp::curved_surface_sigma_factor(1.0); // the stop alone
  const auto result = PMP::feature_preserving_smoothing(stopped, no_rerun);
  const auto without = PMP::feature_preserving_smoothing(
    run_on, dp::residual_correlation_stop(std::numeric_limits<double>::infinity()));
  EXPECT_GE(result.residual_correlation, 0.0);
  EXPECT_EQ(without.residual_correlation, 0.0); // not measured without the stop
  ASSERT_GT(result.iterations, 1u);
  EXPECT_LT(result.iterations, without.iterations);
  const auto before =
    PMP::feature_preserving_smoothing(one_fewer, no_rerun.number_of_iterations(result.iterations - 1));
  EXPECT_LT(before.residual_correlation, 0.0); // the first iteration to reach 0
  const double error = fpsmooth::compare_meshes(clean, stopped).mean_normal_angle_degrees;
  const double error_run_on = fpsmooth::compare_meshes(clean, run_on).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.9 * error_run_on) << error << " against " << error_run_on;
}

TEST(ResidualCorrelationStop, LeavesARegularCadMeshAsTheRmsBoundDoes)
{
  const fpsmooth::Mesh noisy = noisy_grid_cube(0.2);
  fpsmooth::Mesh stopped = noisy, run_on = noisy;
  // (the volume restoration, which follows the stop's loops only, left out)
  const auto result = PMP::feature_preserving_smoothing(stopped, dp::volume_restoration(false));
  const auto without = PMP::feature_preserving_smoothing(
    run_on, dp::residual_correlation_stop(std::numeric_limits<double>::infinity()));
  EXPECT_LT(result.residual_correlation, 0.0);
  EXPECT_EQ(result.iterations, without.iterations);
  EXPECT_EQ(positions(stopped), positions(run_on));
}


// The white-residual bound raise (doc/algorithm.md): under noise in random directions
// the estimate reads the noise low, and the root mean square bound stops the loop while
// what it takes away is still white and the result reads little of the estimate; both
// bounds then grow by half, once, and the error falls. Where the bound does not stop the
// loop so (a clean curved mesh, noise along the normals on a regular CAD mesh) the call
// is bit for bit the one without the raise.
TEST(WhiteResidualBoundRaise, RaisesTheBoundsUnderNoiseInRandomDirections)
{
  const auto [clean, noisy] = data_mesh_and_noisy_copy("mech-holes-shark.off", 0.3, fpsmooth::Noise_direction::RANDOM);
  fpsmooth::Mesh raised = noisy, as_estimated = noisy;
  const auto result = PMP::feature_preserving_smoothing(raised);
  const auto without = PMP::feature_preserving_smoothing(as_estimated, dp::white_residual_bound_raise(false));
  EXPECT_TRUE(result.bounds_raised);
  EXPECT_FALSE(without.bounds_raised);
  EXPECT_GT(result.iterations, without.iterations);
  EXPECT_DOUBLE_EQ(result.displacement_bound, 1.5 * without.displacement_bound);
  const double error = fpsmooth::compare_meshes(clean, raised).mean_normal_angle_degrees;
  const double error_without = fpsmooth::compare_meshes(clean, as_estimated).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.85 * error_without) << error << " against " << error_without;
}

TEST(WhiteResidualBoundRaise, LeavesCleanAndNormalNoiseRunsAsTheyWere)
{
  const fpsmooth::Mesh elephant = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  const fpsmooth::Mesh fandisk = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/fandisk.off");
  fpsmooth::Mesh noisy_fandisk = fandisk;
  fpsmooth::add_gaussian_noise(noisy_fandisk, 0.2, fpsmooth::mean_edge_length(fandisk), 1,
                               fpsmooth::Noise_direction::NORMAL);
  for(const fpsmooth::Mesh* input : {&elephant, static_cast<const fpsmooth::Mesh*>(&noisy_fandisk)})
  {
    fpsmooth::Mesh raised = *input, as_estimated = *input;
    const auto result = PMP::feature_preserving_smoothing(raised, dp::number_of_iterations(10));
    PMP::feature_preserving_smoothing(as_estimated, dp::number_of_iterations(10).white_residual_bound_raise(false));
    EXPECT_FALSE(result.bounds_raised);
    EXPECT_EQ(positions(raised), positions(as_estimated));
  }
}
// The curved-surface rerun (doc/algorithm.md): where the correlation stop ends the loop
// on a smoothly curved surface, the call runs again from the input at twice the
// automatic sigma, which is then the call's result, bit for bit a call with that sigma.
// Thin sheets in the residual correlation (doc/algorithm.md): on the turbine the faces
// beside its blades' rims, whose vertices the filter moves together from the first
// iteration, took the residual correlation above 0 after four iterations; left out, the
// loop runs on and the error falls. Where such faces are few (noisy fandisk and bunny00)
// or most of the mesh (part, its long thin triangles), the call is bit for bit the one
// that counts every face.
TEST(ThinSheetsInTheResidualCorrelation, LetsTheTurbineLoopRunPastItsRims)
{
  const auto [clean, noisy] = data_mesh_and_noisy_copy("turbine.off", 0.2, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh left_out = noisy, counted = noisy;
  const auto result = PMP::feature_preserving_smoothing(left_out);
  const auto over_sheets =
    PMP::feature_preserving_smoothing(counted, dp::correlation_leaves_out_thin_sheets(false));
  EXPECT_GT(result.iterations, over_sheets.iterations);
  const double error = fpsmooth::compare_meshes(clean, left_out).mean_normal_angle_degrees;
  const double error_over_sheets = fpsmooth::compare_meshes(clean, counted).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.995 * error_over_sheets) << error << " against " << error_over_sheets;
}

TEST(ThinSheetsInTheResidualCorrelation, LeavesMeshesWithFewOrMostlyThinSheetsAsTheyWere)
{
  for(const char* name : {"fandisk.off", "bunny00.off", "part.off"})
  {
    const fpsmooth::Mesh noisy = data_mesh_and_noisy_copy(name, 0.2, fpsmooth::Noise_direction::NORMAL).second;
    fpsmooth::Mesh left_out = noisy, counted = noisy;
    PMP::feature_preserving_smoothing(left_out, dp::number_of_iterations(10));
    PMP::feature_preserving_smoothing(counted, dp::number_of_iterations(10).correlation_leaves_out_thin_sheets(false));
    EXPECT_EQ(positions(left_out), positions(counted)) << name;
  }
}

TEST(CurvatureFlowFallback, SmoothsANoisyThinTriangleMeshWhoseMovesWereTakenBack)
{
  // joint at 0.1: every move of the loops is taken back; the flow smooths the vertices,
  // never farther than the vertex bound
  const auto [clean, noisy] = data_mesh_and_noisy_copy("joint.off", 0.1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh flowed = noisy, taken_back = noisy;
  const auto result = PMP::feature_preserving_smoothing(flowed);
  const auto without = PMP::feature_preserving_smoothing(taken_back, dp::curvature_flow_fallback(false));
  EXPECT_FALSE(without.moved_vertices());
  EXPECT_EQ(largest_move(noisy, taken_back), 0.0);
  EXPECT_GT(result.curvature_flow_steps, 0u);
  EXPECT_TRUE(result.moved_vertices());
  EXPECT_LE(largest_move(noisy, flowed), result.displacement_bound * (1 + 1e-12));
  const double error = fpsmooth::compare_meshes(clean, flowed).mean_normal_angle_degrees;
  const double error_without = fpsmooth::compare_meshes(clean, taken_back).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.6 * error_without) << error << " against " << error_without;
}

TEST(CurvatureFlowFallback, StopsWhereItsResidualTurnsCorrelatedWhateverTheNoiseEstimateReads)
{
  // on coarse meshes of thin triangles the estimate misreads the noise: joint at 0.5 mean
  // edge lengths reads about a third of it, and the flow goes on past that, up to twice
  // it, until what it takes away turns correlated; part at 0.1 reads about twice it, and
  // the flow stops short of that, where its residual turns correlated
  struct Case
  {
    const char* name;
    double level;
    bool reads_low;
  };
  for(const Case c : {Case{"joint.off", 0.5, true}, Case{"part.off", 0.1, false}})
  {
    const auto [clean, noisy] = data_mesh_and_noisy_copy(c.name, c.level, fpsmooth::Noise_direction::NORMAL);
    fpsmooth::Mesh flowed = noisy;
    const auto result = PMP::feature_preserving_smoothing(flowed);
    ASSERT_GT(result.curvature_flow_steps, 0u) << c.name;
    const double noise = c.level * fpsmooth::mean_edge_length(clean), moved = rms_move(noisy, flowed);
    if(c.reads_low)
    {
      EXPECT_LT(result.noise_level, 0.4 * noise) << c.name;
      EXPECT_GT(moved, 1.5 * result.noise_level) << c.name << " " << moved / result.noise_level;
    }
    else
    {
      EXPECT_GT(result.noise_level, 1.5 * noise) << c.name;
      EXPECT_LT(moved, 0.75 * result.noise_level) << c.name << " " << moved / result.noise_level;
    }
    const double error = fpsmooth::compare_meshes(clean, flowed).mean_normal_angle_degrees;
    const double error_noisy = fpsmooth::compare_meshes(clean, noisy).mean_normal_angle_degrees;
    EXPECT_LT(error, 0.8 * error_noisy) << c.name << " " << error << " against " << error_noisy;
  }
}

TEST(CurvatureFlowFallback, ReplacesTheResultOfAMeshTooCoarseForItsCreases)
{
  // part at 0.3, seed 2: the loops' result moved, but its feature tail ratio is below 3
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/part.off");
  const fpsmooth::Mesh noisy =
    with_noise(clean, 0.3, fpsmooth::mean_edge_length(clean), 2, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh flowed = noisy, looped = noisy;
  const auto result = PMP::feature_preserving_smoothing(flowed);
  const auto without = PMP::feature_preserving_smoothing(looped, dp::curvature_flow_fallback(false));
  ASSERT_TRUE(without.moved_vertices());
  EXPECT_GT(result.curvature_flow_steps, 0u);
  EXPECT_GT(result.feature_tail_ratio, 0.0);
  EXPECT_LT(result.feature_tail_ratio, 3.0);
  const double error = fpsmooth::compare_meshes(clean, flowed).mean_normal_angle_degrees;
  const double error_without = fpsmooth::compare_meshes(clean, looped).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.8 * error_without) << error << " against " << error_without;
}

TEST(CurvatureFlowFallback, LeavesCleanAndWellSmoothedMeshesAsTheyWere)
{
  // clean elephant: every move is taken back, and the flow's first step takes away the
  // surface's curvature, not white noise; noisy fandisk: the loops' result has crisp creases
  const fpsmooth::Mesh elephant = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  const auto [clean_fandisk, noisy_fandisk] =
    data_mesh_and_noisy_copy("fandisk.off", 0.2, fpsmooth::Noise_direction::NORMAL);
  for(const fpsmooth::Mesh* input : {&elephant, &noisy_fandisk})
  {
    fpsmooth::Mesh with = *input, without = *input;
    const auto result = PMP::feature_preserving_smoothing(with, dp::number_of_iterations(10));
    PMP::feature_preserving_smoothing(without, dp::number_of_iterations(10).curvature_flow_fallback(false));
    EXPECT_EQ(result.curvature_flow_steps, 0u);
    EXPECT_EQ(positions(with), positions(without));
  }
  fpsmooth::Mesh mesh = elephant;
  EXPECT_FALSE(PMP::feature_preserving_smoothing(mesh).moved_vertices());
  EXPECT_EQ(largest_move(elephant, mesh), 0.0);
}

TEST(ThinSheetFairing, FairsTheTurbineRimsTheLoopsMovedBeyondTheNoise)
{
  // the turbine at 0.2: the loops move the vertices by its blades' rims farther than the
  // displacement bound (in root mean square); faired from the input, every other vertex
  // where the loops left it, the rims and the whole mesh have less error and fewer folds
  const auto [clean, noisy] = data_mesh_and_noisy_copy("turbine.off", 0.2, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh faired = noisy, looped = noisy; // (the volume restoration, which moves every vertex, left out)
  const auto result = PMP::feature_preserving_smoothing(faired, dp::volume_restoration(false));
  const auto without =
    PMP::feature_preserving_smoothing(looped, dp::thin_sheet_fairing(false).volume_restoration(false));
  EXPECT_EQ(without.thin_sheet_faired_vertices, 0u);
  EXPECT_GT(result.thin_sheet_faired_vertices, 100u);
  EXPECT_LT(result.thin_sheet_faired_vertices, noisy.number_of_vertices() / 5);
  std::size_t moved = 0;
  for(const auto v : noisy.vertices())
    if(faired.point(v) != looped.point(v))
    {
      ++moved;
      EXPECT_LE(std::sqrt(CGAL::squared_distance(faired.point(v), noisy.point(v))),
                result.displacement_bound * (1 + 1e-12));
    }
  EXPECT_GT(moved, 0u);
  EXPECT_LE(moved, result.thin_sheet_faired_vertices);
  const fpsmooth::Comparison with_fairing = fpsmooth::compare_meshes(clean, faired);
  const fpsmooth::Comparison loops_only = fpsmooth::compare_meshes(clean, looped);
  EXPECT_LT(with_fairing.mean_normal_angle_degrees, 0.9 * loops_only.mean_normal_angle_degrees)
    << with_fairing.mean_normal_angle_degrees << " against " << loops_only.mean_normal_angle_degrees;
  EXPECT_LT(with_fairing.faces_flipped, loops_only.faces_flipped / 2);
}

TEST(ThinSheetFairing, LeavesMeshesWhoseSheetsMovedWithinTheBoundAsTheyWere)
{
  // fandisk (4 faces by thin sheets) and elephant (a few dozen on its result) at 0.2: the
  // loops moved those vertices by about the noise; the clean turbine does not move at all
  for(const char* name : {"fandisk.off", "elephant.off"})
  {
    const fpsmooth::Mesh noisy = data_mesh_and_noisy_copy(name, 0.2, fpsmooth::Noise_direction::NORMAL).second;
    fpsmooth::Mesh with = noisy, without = noisy;
    const auto result = PMP::feature_preserving_smoothing(with);
    PMP::feature_preserving_smoothing(without, dp::thin_sheet_fairing(false));
    EXPECT_EQ(result.thin_sheet_faired_vertices, 0u) << name;
    EXPECT_EQ(positions(with), positions(without)) << name;
  }
  const fpsmooth::Mesh turbine = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/turbine.off");
  fpsmooth::Mesh mesh = turbine;
  EXPECT_EQ(PMP::feature_preserving_smoothing(mesh).thin_sheet_faired_vertices, 0u);
  EXPECT_EQ(largest_move(turbine, mesh), 0.0);
}

TEST(CurvatureFlowFallback, KeepsTheLoopsResultWhereItReadsLittleOfTheNoise)
{
  // CGAL's retinal at 0.3: the loops' result reads as too coarse for its creases (feature
  // tail ratio 2.1), but the estimate on it reads 0.04 of the input's: the noise is gone
  const auto [clean, noisy] = data_mesh_and_noisy_copy("retinal.off", 0.3, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh with = noisy, without = noisy;
  const auto result = PMP::feature_preserving_smoothing(with);
  PMP::feature_preserving_smoothing(without, dp::curvature_flow_fallback(false));
  EXPECT_GT(result.feature_tail_ratio, 0.0);
  EXPECT_LT(result.feature_tail_ratio, 3.0);
  EXPECT_EQ(result.curvature_flow_steps, 0u);
  EXPECT_EQ(positions(with), positions(without));
}

TEST(CurvatureFlowFallback, LeavesAMeshWhoseNoiseReadsBelowAHundredthOfItsEdgesAsItWas)
{
  // CGAL's clean patch-23: the loops take every move back, the flow's first step reads as
  // white (rho -0.20), but the estimate reads 0.002 mean edge lengths: no flow
  const fpsmooth::Mesh patch = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/patch-23.off");
  fpsmooth::Mesh mesh = patch;
  const auto result = PMP::feature_preserving_smoothing(mesh);
  EXPECT_GT(result.noise_level, 0.0);
  EXPECT_LT(result.noise_level, 0.01 * fpsmooth::mean_edge_length(patch));
  EXPECT_EQ(result.curvature_flow_steps, 0u);
  EXPECT_FALSE(result.moved_vertices());
  EXPECT_EQ(largest_move(patch, mesh), 0.0);
}

TEST(CurvedSurfaceRerun, RerunsACurvedMeshAtTwiceTheSigma)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.2, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh rerun = noisy, once = noisy, given = noisy;
  // the rerun alone (no low-pass candidate, no volume restoration, which a given sigma has not either)
  const auto result =
    PMP::feature_preserving_smoothing(rerun, dp::curved_surface_low_pass(false).volume_restoration(false));
  const auto first = PMP::feature_preserving_smoothing(once, dp::curved_surface_sigma_factor(1.0));
  EXPECT_TRUE(result.curved_surface_rerun);
  EXPECT_FALSE(first.curved_surface_rerun);
  EXPECT_GT(result.feature_tail_ratio, 3.0);
  EXPECT_LT(result.feature_tail_ratio, 12.0);
  EXPECT_EQ(first.feature_tail_ratio, 0.0); // measured only where a rerun may follow
  EXPECT_EQ(result.sigma, 2 * first.sigma);
  // the correlation stop ended the near mean's loop first: the rerun has the nearest normal
  EXPECT_TRUE(result.nearest_normal_rerun);
  const auto with_sigma = PMP::feature_preserving_smoothing(given, dp::sigma(2 * first.sigma).near_mean(false));
  EXPECT_FALSE(with_sigma.curved_surface_rerun); // a given sigma never reruns
  EXPECT_EQ(with_sigma.feature_tail_ratio, 0.0);
  EXPECT_EQ(positions(rerun), positions(given));
  EXPECT_EQ(result.iterations, with_sigma.iterations);
  const double error = fpsmooth::compare_meshes(clean, rerun).mean_normal_angle_degrees;
  const double error_once = fpsmooth::compare_meshes(clean, once).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.95 * error_once) << error << " against " << error_once;
}

// A loop that runs every iteration stopped short of the noise too (doc/algorithm.md, "The
// curved-surface rerun"): on bunny00 at 0.3 neither the correlation stop nor the root mean
// square bound ends the near mean's loop within its 30 iterations; the result reads a
// smoothly curved surface, and the call runs again from the input at twice the sigma,
// still with the near mean: bit for bit a call with that sigma, with less error.
TEST(CurvedSurfaceRerun, RerunsACurvedMeshWhoseLoopRanEveryIteration)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/bunny00.off");
  const fpsmooth::Mesh noisy =
    with_noise(clean, 0.3, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh rerun = noisy, once = noisy, given = noisy;
  const auto first = PMP::feature_preserving_smoothing(once, dp::curved_surface_rerun_at_iteration_limit(false));
  EXPECT_FALSE(first.curved_surface_rerun);
  ASSERT_EQ(first.iterations, 30u);
  ASSERT_LT(first.residual_correlation, 0.0); // the correlation stop did not end it
  fpsmooth::Mesh run_on = noisy; // nor the root mean square bound: the loop runs on with one more
  EXPECT_EQ(PMP::feature_preserving_smoothing(run_on, dp::curved_surface_sigma_factor(1.0).number_of_iterations(31))
              .iterations,
            31u);
  const auto result =
    PMP::feature_preserving_smoothing(rerun, dp::curved_surface_low_pass(false).volume_restoration(false));
  EXPECT_TRUE(result.curved_surface_rerun);
  EXPECT_FALSE(result.nearest_normal_rerun);
  EXPECT_GT(result.feature_tail_ratio, 3.0);
  EXPECT_LT(result.feature_tail_ratio, 12.0);
  EXPECT_EQ(result.sigma, 2 * first.sigma);
  PMP::feature_preserving_smoothing(given, dp::sigma(2 * first.sigma));
  EXPECT_EQ(positions(rerun), positions(given));
  const double error = fpsmooth::compare_meshes(clean, rerun).mean_normal_angle_degrees;
  const double error_once = fpsmooth::compare_meshes(clean, once).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.98 * error_once) << error << " against " << error_once;
}

// The near mean (doc/algorithm.md, "The near mean"): on a noisy cube, whose loop the
// correlation stop does not end, the near mean's result is the call's, with less error
// than the nearest normal's; on the noisy elephant the stop ends the near mean's loop,
// and the call's result is, bit for bit, that of the call with the nearest normal.
TEST(NearMean, TheCorrelationStopSendsTheCallBackToTheNearestNormal)
{
  const fpsmooth::Mesh clean_cube = fpsmooth::make_grid_cube(16), noisy_cube = noisy_grid_cube(0.3);
  fpsmooth::Mesh near = noisy_cube, nearest = noisy_cube;
  const auto near_result = PMP::feature_preserving_smoothing(near);
  PMP::feature_preserving_smoothing(nearest, dp::near_mean(false));
  EXPECT_FALSE(near_result.nearest_normal_rerun);
  const double near_error = fpsmooth::compare_meshes(clean_cube, near).mean_normal_angle_degrees;
  const double nearest_error = fpsmooth::compare_meshes(clean_cube, nearest).mean_normal_angle_degrees;
  EXPECT_LT(near_error, 0.9 * nearest_error) << near_error << " against " << nearest_error;

  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  const fpsmooth::Mesh noisy =
    with_noise(clean, 0.2, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh by_default = noisy, with_nearest = noisy, near_alone = noisy;
  const auto result = PMP::feature_preserving_smoothing(by_default);
  const auto with_nearest_result = PMP::feature_preserving_smoothing(with_nearest, dp::near_mean(false));
  EXPECT_TRUE(result.nearest_normal_rerun);
  EXPECT_FALSE(with_nearest_result.nearest_normal_rerun);
  EXPECT_EQ(positions(by_default), positions(with_nearest));
  EXPECT_EQ(result.iterations, with_nearest_result.iterations);
  // the near mean's loop alone, without the stop, flattens the elephant more
  PMP::feature_preserving_smoothing(near_alone, dp::residual_correlation_stop(std::numeric_limits<double>::infinity()));
  EXPECT_LT(fpsmooth::compare_meshes(clean, by_default).mean_normal_angle_degrees,
            fpsmooth::compare_meshes(clean, near_alone).mean_normal_angle_degrees);
}

// Guidance normals at high noise (doc/algorithm.md, "Guidance normals at high noise"):
// their share of the feature side grows linearly from 0 at an estimated noise level of
// 0.3 mean edge lengths to 1 at 0.31, in the near mean's loop of the feature-weighted
// filter only.
TEST(HighNoiseGuidance, ShareGrowsFromThreeTenthsToThirtyOneHundredthsOfTheEdgeLength)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  fps::Smoothing_settings settings;
  settings.near_mean = true;
  settings.high_noise_guidance = true;
  fps::Working_arrays wm;
  wm.mean_edge_length = 2.0;
  PMP::Feature_preserving_smoothing_result outcome;
  auto share_at = [&](double level) {
    outcome.noise_level = level * wm.mean_edge_length;
    return fps::high_noise_guidance_share(settings, wm, outcome);
  };
  EXPECT_EQ(share_at(0.0), 0.0);
  EXPECT_EQ(share_at(0.3), 0.0);
  EXPECT_NEAR(share_at(0.305), 0.5, 1e-9);
  EXPECT_EQ(share_at(0.31), 1.0);
  EXPECT_EQ(share_at(0.35), 1.0);
  EXPECT_EQ(share_at(0.6), 1.0);
  settings.near_mean = false;
  EXPECT_EQ(share_at(0.6), 0.0);
  settings.near_mean = true;
  settings.filter = PMP::Normal_filter::BILATERAL;
  EXPECT_EQ(share_at(0.6), 0.0);
  settings.filter = PMP::Normal_filter::FEATURE_WEIGHTED;
  settings.high_noise_guidance = false;
  EXPECT_EQ(share_at(0.6), 0.0);
}

// On fandisk at 0.6 mean edge lengths of noise the estimate reads 0.34 of them and the
// guidance normals take most of the near mean's place, with a sixth less error or more; at
// 0.3 (the estimate reads 0.24) the call is, bit for bit, the one without them.
TEST(HighNoiseGuidance, SmoothsAVeryNoisyFandiskCloserToTheCleanOne)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/fandisk.off");
  const double edge = fpsmooth::mean_edge_length(clean);
  fpsmooth::Mesh guided = with_noise(clean, 0.6, edge, 1, fpsmooth::Noise_direction::NORMAL), near = guided;
  const auto result = PMP::feature_preserving_smoothing(guided);
  PMP::feature_preserving_smoothing(near, dp::high_noise_guidance(false));
  EXPECT_GT(result.high_noise_guidance, 0.5);
  const double error = fpsmooth::compare_meshes(clean, guided).mean_normal_angle_degrees;
  const double near_error = fpsmooth::compare_meshes(clean, near).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.85 * near_error) << error << " against " << near_error;

  fpsmooth::Mesh by_default = with_noise(clean, 0.3, edge, 1, fpsmooth::Noise_direction::NORMAL),
                 without = by_default;
  EXPECT_EQ(PMP::feature_preserving_smoothing(by_default).high_noise_guidance, 0.0);
  PMP::feature_preserving_smoothing(without, dp::high_noise_guidance(false));
  EXPECT_EQ(positions(by_default), positions(without));
}

// At 0.5 mean edge lengths of noise fandisk's estimate reads 0.32 of them, past the full
// share's 0.31: the feature side is the guidance normal alone, and the call ends closer to
// the clean mesh than the guided filter at its published settings (20 iterations of 10
// vertex steps; doc/algorithm.md, "Guidance normals at high noise").
TEST(HighNoiseGuidance, TakesTheWholeFeatureSideOnAVeryNoisyFandiskAndBeatsTheGuidedFilter)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/fandisk.off");
  fpsmooth::Mesh by_default =
                   with_noise(clean, 0.5, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL),
                 guided = by_default;
  EXPECT_EQ(PMP::feature_preserving_smoothing(by_default).high_noise_guidance, 1.0);
  PMP::feature_preserving_smoothing(guided, dp::normal_filter(PMP::Normal_filter::GUIDED).number_of_iterations(20));
  const double error = fpsmooth::compare_meshes(clean, by_default).mean_normal_angle_degrees;
  const double guided_error = fpsmooth::compare_meshes(clean, guided).mean_normal_angle_degrees;
  EXPECT_LT(error, guided_error) << error << " against " << guided_error;
}

// Where the correlation stop ends the nearest normal's loop on `noisy` (the loop that runs
// where it ended the near mean's) and the result's feature tail ratio lies in [lowest,
// highest], outside the curved-surface band, the call keeps it.
namespace {
void expect_first_result_kept(const fpsmooth::Mesh& noisy, double lowest, double highest)
{
  fpsmooth::Mesh mesh = noisy, once = noisy;
  const auto result = PMP::feature_preserving_smoothing(mesh, dp::near_mean(false));
  PMP::feature_preserving_smoothing(once, dp::curved_surface_sigma_factor(1.0).near_mean(false));
  EXPECT_GE(result.residual_correlation, 0.0); // the stop ended the loop
  EXPECT_LT(result.iterations, 30u);
  EXPECT_GE(result.feature_tail_ratio, lowest);
  EXPECT_LE(result.feature_tail_ratio, highest);
  EXPECT_FALSE(result.curved_surface_rerun);
  EXPECT_EQ(positions(mesh), positions(once));
}
} // namespace

// Crisp creases under strong noise: the stop ends the loop, but the result's feature
// tail ratio reads the creases and the call keeps it (twice the sigma rounds them).
TEST(CurvedSurfaceRerun, KeepsTheResultOfAMeshWithCrispCreases)
{
  fpsmooth::Mesh noisy = fpsmooth::make_grid_cube(16);
  fpsmooth::add_gaussian_noise(noisy, 0.6, fpsmooth::median_edge_length(noisy), 3, fpsmooth::Noise_direction::RANDOM);
  expect_first_result_kept(noisy, 12.0, std::numeric_limits<double>::infinity());
}

// A coarse mesh of long thin triangles, each face's neighbourhood spanning a crease: the
// measure is nearly as large everywhere as on the creases, and the call keeps its result.
TEST(CurvedSurfaceRerun, KeepsTheResultOfAMeshTooCoarseForItsCreases)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/part.off");
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.2, fpsmooth::mean_edge_length(clean), 2, fpsmooth::Noise_direction::NORMAL);
  expect_first_result_kept(noisy, std::numeric_limits<double>::min(), 3.0); // measured, so above 0
}

// Flat bands meeting at a few sharp edges (doc/algorithm.md, "The curved-surface rerun"
// and "Flat bands: more vertex steps"): on the square torus of 50 176 faces at 0.3 mean
// edge lengths of noise the loop runs every iteration, and the faces with a vertex on an
// edge are 1 / 14 of all, fewer than the tenth above the 90th percentile: the feature
// tail ratio reads a curved surface, but the tail rises steeply from the 90th to the 95th
// percentile. The call does not rerun at twice the sigma, which rounds the edges, but
// with 3 vertex steps per iteration: bit for bit a call with them, with less error than
// the first result, and that with less than twice the sigma.
TEST(CurvedSurfaceRerun, FlatBandsMeetingAtAFewSharpEdgesRerunWithMoreVertexSteps)
{
  const fpsmooth::Mesh clean = to_mesh<fpsmooth::Mesh>(square_torus(28));
  const fpsmooth::Mesh noisy = with_noise(clean, 0.3, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh mesh = noisy, once = noisy, three_steps = noisy, twice = noisy;
  const auto result = PMP::feature_preserving_smoothing(mesh);
  const auto first = PMP::feature_preserving_smoothing(once, dp::curved_surface_sigma_factor(1.0));
  EXPECT_EQ(first.iterations, 30u);
  EXPECT_FALSE(first.flat_patch_rerun);
  EXPECT_GT(result.feature_tail_ratio, 3.0);
  EXPECT_LT(result.feature_tail_ratio, 12.0);
  EXPECT_GT(result.feature_tail_rise, 100.0);
  EXPECT_FALSE(result.curved_surface_rerun);
  EXPECT_TRUE(result.flat_patch_rerun);
  EXPECT_EQ(result.sigma, first.sigma);
  const auto given = PMP::feature_preserving_smoothing(three_steps, dp::vertex_update_iterations(3));
  EXPECT_FALSE(given.flat_patch_rerun); // 3 steps already: no rerun
  EXPECT_EQ(positions(mesh), positions(three_steps));
  PMP::feature_preserving_smoothing(twice, dp::sigma(2 * first.sigma));
  const double error = fpsmooth::compare_meshes(clean, mesh).mean_normal_angle_degrees;
  const double error_first = fpsmooth::compare_meshes(clean, once).mean_normal_angle_degrees;
  const double error_twice = fpsmooth::compare_meshes(clean, twice).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.7 * error_first) << error << " against " << error_first;
  EXPECT_LT(error_first, 0.7 * error_twice) << error_first << " against " << error_twice;
}

// A threshold the first iteration already reaches stops the loop after it.
TEST(ResidualCorrelationStop, ALowThresholdStopsAfterTheFirstIteration)
{
  const fpsmooth::Mesh noisy = noisy_grid_cube(0.2);
  fpsmooth::Mesh mesh = noisy;
  const auto result = PMP::feature_preserving_smoothing(mesh, dp::residual_correlation_stop(-1.0));
  EXPECT_EQ(result.iterations, 1u);
  EXPECT_GT(largest_move(noisy, mesh), 0.0);
}

TEST(DoNoHarm, ZeroBoundMovesNothingAndStillReportsTheMeasures)
{
  const fpsmooth::Mesh noisy = noisy_grid_cube(0.1);
  fpsmooth::Mesh mesh = noisy;
  auto s = mesh.add_property_map<fpsmooth::Mesh::Face_index, double>("f:s", -1).first;
  const auto result = PMP::feature_preserving_smoothing(mesh, dp::displacement_bound(0.0).face_feature_measure_map(s));
  EXPECT_EQ(result.iterations, 0u);
  EXPECT_EQ(largest_move(noisy, mesh), 0.0);
  double largest_measure = 0;
  for(auto f : mesh.faces())
    largest_measure = std::max(largest_measure, s[f]);
  EXPECT_GT(largest_measure, 0.0); // the measures of the input
}

TEST(DoNoHarm, TheBoundKeepsTheResultCloseToTheInputOnThinTriangles)
{
  // joint: long thin triangles, where free vertices fold faces over; bounded, every
  // vertex stays within 4 estimated noise deviations of where the noise put it
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/joint.off");
  const fpsmooth::Mesh noisy =
    with_noise(clean, 0.1, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh bounded = noisy, unbounded = noisy;
  const auto result = PMP::feature_preserving_smoothing(bounded);
  PMP::feature_preserving_smoothing(unbounded, dp::displacement_bound(std::numeric_limits<double>::infinity()));
  EXPECT_LE(largest_move(noisy, bounded), result.displacement_bound * (1 + 1e-12));
  EXPECT_LT(fpsmooth::compare_meshes(clean, bounded).hausdorff_per_diagonal,
            fpsmooth::compare_meshes(clean, unbounded).hausdorff_per_diagonal);
}

TEST(DoNoHarm, TheRmsBoundStopsTheSmoothingOnceTheVerticesMovedAsFarAsTheNoiseExplains)
{
  const fpsmooth::Mesh noisy = noisy_grid_cube(0.3);
  fpsmooth::Mesh automatic = noisy, given = noisy, vertex_bound_only = noisy;
  const auto counted = dp::count_untangling_in_bounds(true); // every move counts (the corners fold faces)
  const auto result = PMP::feature_preserving_smoothing(automatic, counted);
  EXPECT_LE(rms_move(noisy, automatic), result.rms_displacement_bound * (1 + 1e-12));

  // a smaller bound stops the loop early, with the displacements scaled onto the bound
  const double bound = 0.25 * result.rms_displacement_bound;
  const auto given_result =
    PMP::feature_preserving_smoothing(given, dp::rms_displacement_bound(bound).count_untangling_in_bounds(true));
  EXPECT_EQ(given_result.rms_displacement_bound, bound);
  EXPECT_EQ(given_result.displacement_bound, result.displacement_bound); // still automatic
  EXPECT_LT(given_result.iterations, 30u);
  EXPECT_NEAR(rms_move(noisy, given), bound, 1e-9 * bound);

  // a vertex bound given alone replaces the automatic rule: no root mean square bound
  const auto vertex_result =
    PMP::feature_preserving_smoothing(vertex_bound_only, dp::displacement_bound(result.displacement_bound));
  EXPECT_EQ(vertex_result.rms_displacement_bound, std::numeric_limits<double>::infinity());
  EXPECT_EQ(vertex_result.iterations, 30u);
  EXPECT_GT(rms_move(noisy, vertex_bound_only), rms_move(noisy, given));
}

TEST(DoNoHarm, TheRmsBoundChangesACleanCurvedMeshLess)
{
  // elephant, clean and coarse: its shape varies at the scale of its edges, which the
  // estimate reads as noise; the root mean square bound limits how much of it goes
  // (measured: 9.2 degrees of normal change without it, 6.7 with it)
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  fpsmooth::Mesh with_bound = clean, without = clean;
  const auto result = PMP::feature_preserving_smoothing(with_bound, dp::residual_noise_correction(0u));
  PMP::feature_preserving_smoothing(without, dp::rms_displacement_bound(std::numeric_limits<double>::infinity()));
  EXPECT_LE(rms_move(clean, with_bound), result.rms_displacement_bound * (1 + 1e-12));
  EXPECT_LT(fpsmooth::compare_meshes(clean, with_bound).mean_normal_angle_degrees,
            0.85 * fpsmooth::compare_meshes(clean, without).mean_normal_angle_degrees);
}

// The input's noise estimate also reads the clean surface (the elephant's coarse
// curvature); the result's estimate, once the noise is gone, reads only that, and less
// of it than the clean surface, as the loop flattens it too: the correction takes 1.5
// times the result's reading for the clean surface's. The bound then follows the
// difference in quadrature, and the clean elephant comes back almost as it went in
// (measured: 6.5 degrees of normal change without the correction, 3.3 with the result's
// reading taken as it is in 2 rounds, 0.000 with the default).
TEST(DoNoHarm, TheResidualNoiseCorrectionTakesTheResultsReadingForTheCleanSurface)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  fpsmooth::Mesh corrected = clean, uncorrected = clean, read_as_it_is = clean;
  // the correction alone: the residual correlation stop also ends the loop early here; with
  // the nearest normal, which leaves more of the elephant's curvature for the correction
  // to take back than the near mean (whose loop the correction returns as it went in)
  const auto no_stop = dp::residual_correlation_stop(std::numeric_limits<double>::infinity()).near_mean(false);
  const auto result = PMP::feature_preserving_smoothing(corrected, no_stop);
  const auto plain = PMP::feature_preserving_smoothing(uncorrected, no_stop.residual_noise_correction(0u));
  const auto factor_1 = PMP::feature_preserving_smoothing(
    read_as_it_is, no_stop.residual_noise_correction(2u).clean_surface_reading_factor(1.0));
  EXPECT_EQ(plain.residual_noise_level, 0.0);
  EXPECT_EQ(result.noise_level, plain.noise_level);
  const double e0 = result.noise_level, e1 = result.residual_noise_level;
  EXPECT_GT(e1, 0.0);
  EXPECT_LE(result.rms_displacement_bound,
            1.5 * std::sqrt(std::max(0.0, e0 * e0 - 2.25 * e1 * e1)) * (1 + 1e-12));
  EXPECT_LT(result.rms_displacement_bound, factor_1.rms_displacement_bound);
  EXPECT_LT(factor_1.rms_displacement_bound, plain.rms_displacement_bound);
  EXPECT_LE(rms_move(clean, corrected), result.rms_displacement_bound * (1 + 1e-12));
  const double change_1 = fpsmooth::compare_meshes(clean, read_as_it_is).mean_normal_angle_degrees;
  EXPECT_LT(change_1, 0.6 * fpsmooth::compare_meshes(clean, uncorrected).mean_normal_angle_degrees);
  EXPECT_LT(fpsmooth::compare_meshes(clean, corrected).mean_normal_angle_degrees, std::min(0.5, 0.2 * change_1));

  // on a noisy CAD mesh the result reads little: the smoothing is nearly the same
  const fpsmooth::Mesh cube = fpsmooth::make_grid_cube(16), noisy = noisy_grid_cube(0.3);
  fpsmooth::Mesh cube_corrected = noisy, cube_uncorrected = noisy;
  const auto cube_result = PMP::feature_preserving_smoothing(cube_corrected);
  PMP::feature_preserving_smoothing(cube_uncorrected, dp::residual_noise_correction(0u));
  EXPECT_LT(cube_result.residual_noise_level, 0.2 * cube_result.noise_level);
  EXPECT_NEAR(fpsmooth::compare_meshes(cube, cube_corrected).mean_normal_angle_degrees,
              fpsmooth::compare_meshes(cube, cube_uncorrected).mean_normal_angle_degrees,
              0.02 * fpsmooth::compare_meshes(cube, cube_uncorrected).mean_normal_angle_degrees);
}

// Fewer than 64 quadric fits cannot tell noise from shape: a grid of 7 x 7 squares (64
// vertices, the corners' 2-rings too small to fit) under noise reads no noise and is
// left as it is, where one of 12 x 12 squares under the same noise reads it.
TEST(DoNoHarm, TooFewVerticesToTellNoiseFromShapeAreLeftAsTheyAre)
{
  Soup small = grid(7), large = grid(12);
  perturb(small, 0.1 / 7, 1, true);
  perturb(large, 0.1 / 12, 1, true);
  expect_returned_unchanged(to_mesh<fpsmooth::Mesh>(small), "noisy 7 x 7 grid");
  fpsmooth::Mesh mesh = to_mesh<fpsmooth::Mesh>(large);
  EXPECT_GT(PMP::feature_preserving_smoothing(mesh).noise_level, 0.0);
}

// The low-pass candidate (doc/algorithm.md, "The low-pass candidate"): on the noisy
// elephant the curved-surface rerun's result scores worse than the low-pass filter, which
// the call returns; it has less error than the rerun's result, the same for every number
// of threads.
TEST(LowPassCandidate, ReplacesTheRerunsResultOnANoisyElephant)
{
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/elephant.off");
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, 0.2, fpsmooth::mean_edge_length(clean), 1, fpsmooth::Noise_direction::NORMAL);
  fpsmooth::Mesh low_pass = noisy, rerun = noisy, parallel = noisy;
  const auto result = PMP::feature_preserving_smoothing(low_pass);
  const auto rerun_only = PMP::feature_preserving_smoothing(rerun, dp::curved_surface_low_pass(false));
  PMP::feature_preserving_smoothing<CGAL::Parallel_if_available_tag>(parallel);
  EXPECT_TRUE(result.curved_surface_rerun);
  EXPECT_GT(result.low_pass_steps, 0u);
  EXPECT_EQ(rerun_only.low_pass_steps, 0u);
  EXPECT_EQ(positions(low_pass), positions(parallel));
  const double error = fpsmooth::compare_meshes(clean, low_pass).mean_normal_angle_degrees;
  const double error_rerun = fpsmooth::compare_meshes(clean, rerun).mean_normal_angle_degrees;
  EXPECT_LT(error, 0.95 * error_rerun) << error << " against " << error_rerun;
}

namespace {

// The error of the low-pass filter's steps chosen by the normal-error risk, and the least
// error of its first `tried_steps` steps (by trying every step against the clean mesh), on
// `file` under Gaussian noise of `level` mean edge lengths along the normals (seed 2).
struct Low_pass_errors
{
  double chosen, best;
  unsigned int steps;
  // the choice, and that of the same filter against a score it cannot beat (0)
  PMP::internal::Feature_preserving_smoothing::Low_pass_choice choice, lost;
};

Low_pass_errors low_pass_errors(const std::string& file, double level, int tried_steps)
{
  namespace fps = PMP::internal::Feature_preserving_smoothing;
  const fpsmooth::Mesh clean = fpsmooth::read_triangle_mesh(std::string(FPSMOOTH_TEST_DATA) + "/" + file);
  std::vector<fps::Triangle> triangles;
  for(auto f : clean.faces())
  {
    fps::Triangle t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(clean.halfedge(f), clean))
      t[k++] = fps::Index(v.idx());
    triangles.push_back(t);
  }
  const std::size_t n = clean.number_of_vertices();
  const fps::Compressed_rows vertex_faces = fps::incident_faces(triangles, n);
  const std::vector<unsigned char> free_vertices(n, 0);
  auto points = [&](const fpsmooth::Mesh& mesh) {
    std::vector<fps::Vec3> p;
    for(auto v : mesh.vertices())
      p.push_back(fps::to_vec3(mesh.point(v)));
    return p;
  };
  fps::Face_geometry clean_geometry, geometry;
  fps::compute_face_geometry<CGAL::Sequential_tag>(triangles, points(clean), clean_geometry, false);
  auto error_of = [&](const std::vector<fps::Vec3>& p) {
    fps::compute_face_geometry<CGAL::Sequential_tag>(triangles, p, geometry, false);
    double sum = 0;
    for(std::size_t t = 0; t < triangles.size(); ++t)
      sum += std::acos(std::clamp(fps::dot(geometry.normals[t], clean_geometry.normals[t]), -1.0, 1.0));
    return sum / double(triangles.size());
  };
  fpsmooth::Mesh noisy = clean;
  fpsmooth::add_gaussian_noise(noisy, level, fpsmooth::mean_edge_length(clean), 2, fpsmooth::Noise_direction::NORMAL);
  const std::vector<fps::Vec3> input = points(noisy);
  const std::vector<fps::Vec3> normals = fps::vertex_normals<CGAL::Sequential_tag>(triangles, vertex_faces, input);
  const fps::Umbrella_rings rings = fps::umbrella_rings<CGAL::Sequential_tag>(triangles, vertex_faces, free_vertices);
  const fps::Low_pass_choice choice =
    fps::least_risk_low_pass<CGAL::Sequential_tag>(triangles, rings, input, normals, 200, 10);
  const std::vector<fps::Vec3> chosen = fps::low_pass_filtered<CGAL::Sequential_tag>(rings, input, choice.steps);
  std::vector<fps::Vec3> filtered = input, buffer;
  double best = std::numeric_limits<double>::infinity();
  for(int step = 1; step <= tried_steps; ++step)
  {
    fps::low_pass_step<CGAL::Sequential_tag>(rings, filtered, buffer);
    best = std::min(best, error_of(filtered));
  }
  const fps::Low_pass_choice lost =
    fps::least_risk_low_pass<CGAL::Sequential_tag>(triangles, rings, input, normals, 200, 10, 0.0);
  return Low_pass_errors{error_of(chosen), best, choice.steps, choice, lost};
}

} // namespace

// The normal-error risk chooses the low-pass filter's steps without knowing the noise:
// on the elephant under three noise levels, the error of its choice is within 3% of the
// best step's, found by trying every step against the clean mesh.
TEST(LowPassCandidate, ChoosesStepsNearTheBestOnANoisyElephant)
{
  for(double level : {0.1, 0.2, 0.3})
  {
    const Low_pass_errors e = low_pass_errors("elephant.off", level, 60);
    EXPECT_GT(e.steps, 0u) << level;
    EXPECT_LT(e.chosen, 1.03 * e.best) << level << ": " << e.steps << " steps";
  }
}

// On a dense, smooth scan the best step for the normals lies far beyond the best for the
// heights, where the generalised cross-validation stopped (bunny00 at 0.1: 15 steps and
// 2.55 degrees against the best 36 and 2.31, doc/algorithm.md): the risk's choice is
// within 3% of the best step's error.
TEST(LowPassCandidate, ChoosesStepsNearTheBestOnADenseScan)
{
  const Low_pass_errors e = low_pass_errors("bunny00.off", 0.1, 60);
  EXPECT_GT(e.steps, 20u);
  EXPECT_LT(e.chosen, 1.03 * e.best) << e.steps << " steps";
  // Against a score it cannot beat the filter stops once its least score has held for
  // the patience, with the same least score and variance, and no later step.
  EXPECT_EQ(e.lost.least_gcv, e.choice.least_gcv);
  EXPECT_EQ(e.lost.noise_variance, e.choice.noise_variance);
  EXPECT_LE(e.lost.steps, e.choice.steps);
}

namespace {

namespace fps = PMP::internal::Feature_preserving_smoothing;

// The regular tetrahedron of test_meshes::tetrahedron() (volume 8/3, outward) as flat arrays.
struct Flat_tetrahedron
{
  std::vector<fps::Triangle> triangles;
  std::vector<fps::Vec3> positions;
  Flat_tetrahedron()
  {
    const Soup soup = tetrahedron();
    for(const auto& t : soup.triangles)
      triangles.push_back(fps::Triangle{fps::Index(t[0]), fps::Index(t[1]), fps::Index(t[2])});
    for(const auto& p : soup.points)
      positions.push_back(fps::Vec3{p[0], p[1], p[2]});
  }
};

} // namespace

TEST(VolumeRestoration, OffsetVolumeKnownAnswers)
{
  // moved along d(p) = p, the tetrahedron is scaled by 1 + t: V = 8/3 (1 + t)^3, V' = 8 (1 + t)^2;
  // enclosed_volume() is V(0), and its sign turns with the faces' orientation
  const Flat_tetrahedron tet;
  EXPECT_NEAR(fps::enclosed_volume<CGAL::Parallel_if_available_tag>(tet.triangles, tet.positions), 8.0 / 3.0, 1e-12);
  std::vector<fps::Triangle> reversed = tet.triangles;
  for(fps::Triangle& t : reversed)
    std::swap(t[1], t[2]);
  EXPECT_NEAR(fps::enclosed_volume<CGAL::Sequential_tag>(reversed, tet.positions), -8.0 / 3.0, 1e-12);
  for(double t : {0.0, 0.5, -0.25})
  {
    const std::array<double, 2> v = fps::offset_volume<CGAL::Sequential_tag>(tet.triangles, tet.positions, tet.positions, t);
    EXPECT_NEAR(v[0], 8.0 / 3.0 * std::pow(1 + t, 3), 1e-12) << t;
    EXPECT_NEAR(v[1], 8.0 * std::pow(1 + t, 2), 1e-12) << t;
  }
}

TEST(VolumeRestoration, RestoresTheVolumeOfAShrunkTetrahedron)
{
  // shrunk to 0.9 about its centre, the tetrahedron gets 8/3 back by moving each vertex
  // 0.1 sqrt(3) along its unit normal (which points from the centre); held within a
  // smaller largest offset, or within 0.1 of where it was, it moves by that much; a
  // vertex that may not move stays, and the others still restore the volume
  Flat_tetrahedron tet;
  for(fps::Vec3& p : tet.positions)
    p = 0.9 * p;
  const fps::Compressed_rows vertex_faces = fps::incident_faces(tet.triangles, 4);
  const std::vector<unsigned char> all(4, 1);
  const std::vector<double> unbounded(4, std::numeric_limits<double>::infinity()), tenth(4, 0.1);
  auto restore = [&](const std::vector<unsigned char>& movable, const std::vector<double>& radii, double largest,
                     std::vector<fps::Vec3>& p) {
    return fps::restore_enclosed_volume<CGAL::Sequential_tag>(tet.triangles, vertex_faces, movable, tet.positions,
                                                              radii, 8.0 / 3.0, largest, p);
  };
  std::vector<fps::Vec3> restored = tet.positions;
  EXPECT_NEAR(restore(all, unbounded, 1.0, restored), 0.1 * std::sqrt(3.0), 1e-12);
  for(std::size_t v = 0; v < 4; ++v)
    EXPECT_NEAR(fps::length(restored[v] - (1.0 / 0.9) * tet.positions[v]), 0.0, 1e-12);
  std::vector<fps::Vec3> held = tet.positions, in_balls = tet.positions;
  EXPECT_EQ(restore(all, unbounded, 0.05, held), 0.05);
  restore(all, tenth, 1.0, in_balls); // each vertex held within 0.1 of where it was
  for(std::size_t v = 0; v < 4; ++v)
  {
    EXPECT_NEAR(fps::length(held[v] - tet.positions[v]), 0.05, 1e-12);
    EXPECT_NEAR(fps::length(in_balls[v] - tet.positions[v]), 0.1, 1e-12);
  }
  std::vector<unsigned char> three = all;
  three[0] = 0;
  std::vector<fps::Vec3> partly = tet.positions;
  restore(three, unbounded, 1.0, partly);
  EXPECT_EQ(fps::length(partly[0] - tet.positions[0]), 0.0);
  const std::vector<fps::Vec3> none(4);
  EXPECT_NEAR(fps::offset_volume<CGAL::Sequential_tag>(tet.triangles, partly, none, 0.0)[0], 8.0 / 3.0, 1e-12);
}

TEST(VolumeRestoration, TheDefaultCallGivesAClosedMeshTheInputsVolumeBack)
{
  // the turbine at 0.2: the loops shrink its thin blades by about 4%; restored, the result
  // encloses the noisy input's volume, for as much error; an open mesh keeps what the
  // loops left
  const fpsmooth::Mesh noisy = data_mesh_and_noisy_copy("turbine.off", 0.2, fpsmooth::Noise_direction::NORMAL).second;
  fpsmooth::Mesh restored = noisy, looped = noisy;
  const auto result = PMP::feature_preserving_smoothing(restored);
  const auto without = PMP::feature_preserving_smoothing(looped, dp::volume_restoration(false));
  EXPECT_EQ(without.volume_restoration_offset, 0.0);
  EXPECT_GT(result.volume_restoration_offset, 0.0);
  EXPECT_LE(result.volume_restoration_offset, result.rms_displacement_bound);
  EXPECT_NEAR(*fpsmooth::compare_meshes(noisy, restored).volume_change, 0.0, 1e-9);
  EXPECT_LT(*fpsmooth::compare_meshes(noisy, looped).volume_change, -0.02);
  const fpsmooth::Mesh clean = data_mesh_and_noisy_copy("turbine.off", 0.2, fpsmooth::Noise_direction::NORMAL).first;
  EXPECT_LT(fpsmooth::compare_meshes(clean, restored).mean_normal_angle_degrees,
            1.01 * fpsmooth::compare_meshes(clean, looped).mean_normal_angle_degrees);
  fpsmooth::Mesh open = to_mesh<fpsmooth::Mesh>(grid(16));
  fpsmooth::add_gaussian_noise(open, 0.2, fpsmooth::mean_edge_length(open), 1, fpsmooth::Noise_direction::NORMAL);
  EXPECT_EQ(PMP::feature_preserving_smoothing(open).volume_restoration_offset, 0.0);
}
