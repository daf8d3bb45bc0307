// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Google Benchmark of each building block of one iteration and of the whole call, on a
// Loop-subdivided noisy mesh (an icosahedron subdivided `range(0)` times: 20 * 4^L
// faces), sequential and parallel. The blocks are timed as the loop runs them, on the
// flat working arrays. Not a test: CI runs it once with tiny times as a smoke run.
#include "metrics.h"
#include "noise.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/smoothing_loop.h>
#include <CGAL/subdivision_method_3.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace fps = PMP::internal::Feature_preserving_smoothing;

namespace {

// A unit sphere: the icosahedron Loop-subdivided `levels` times and projected out, with
// Gaussian noise of 0.2 mean edge lengths (cached per level).
const fpsmooth::Mesh& noisy_sphere(int levels)
{
  static std::map<int, fpsmooth::Mesh> cache;
  auto found = cache.find(levels);
  if(found != cache.end())
    return found->second;
  fpsmooth::Mesh mesh;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double corners[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int triangles[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},  {3, 6, 8},
                                {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},  {9, 8, 1}};
  std::vector<fpsmooth::Mesh::Vertex_index> v;
  for(const auto& c : corners)
    v.push_back(mesh.add_vertex(fpsmooth::Point(c[0], c[1], c[2])));
  for(const auto& f : triangles)
    mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  for(auto u : mesh.vertices())
    mesh.point(u) = CGAL::ORIGIN + (mesh.point(u) - CGAL::ORIGIN) / std::sqrt((mesh.point(u) - CGAL::ORIGIN).squared_length());
  fpsmooth::add_gaussian_noise(mesh, 0.2, fpsmooth::mean_edge_length(mesh), 1, fpsmooth::Noise_direction::NORMAL);
  return cache.emplace(levels, std::move(mesh)).first->second;
}

// The state one iteration works on, built as feature_preserving_smoothing() builds it.
struct Iteration_state
{
  fpsmooth::Mesh mesh;
  PMP::Face_neighborhoods<fpsmooth::Mesh> neighborhoods;
  fps::Working_mesh<fpsmooth::Mesh> wm;
  fps::Face_geometry geometry;
  std::vector<double> measures;
  std::vector<fps::Vec3> targets, new_positions;

  explicit Iteration_state(int levels)
    : mesh(noisy_sphere(levels)),
      neighborhoods(
        PMP::compute_face_neighborhoods(fps::in_locality_order(faces(mesh), mesh, get(CGAL::vertex_point, mesh)), mesh)),
      wm(fps::make_working_mesh(mesh, neighborhoods.faces(), get(CGAL::vertex_point, mesh),
                                CGAL::Static_boolean_property_map<fpsmooth::Mesh::Vertex_index, false>(),
                                get(CGAL::vertex_index, mesh), get(CGAL::face_index, mesh)))
  {
    fps::compute_face_geometry<CGAL::Sequential_tag>(wm.triangles, wm.positions, geometry);
    fps::compute_feature_measures<CGAL::Sequential_tag>(neighborhoods.rows(), geometry.normals, measures);
    sigma = fps::automatic_sigma(measures, geometry.normals);
    fps::filter_face_normals_pass<CGAL::Sequential_tag>(PMP::Normal_filter::FEATURE_WEIGHTED, neighborhoods.rows(),
                                                        geometry, PMP::Feature_preserving_smoothing_result{0, sigma},
                                                        fps::Feature_side::NEAR_MEAN, &measures, nullptr, targets);
  }
  double sigma = 0;
};

void set_counters(benchmark::State& state, std::size_t faces)
{
  state.counters["faces"] = double(faces);
  state.counters["ns_per_face"] =
    benchmark::Counter(double(faces) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <typename Tag>
void BM_neighborhoods(benchmark::State& state)
{
  const fpsmooth::Mesh& mesh = noisy_sphere(int(state.range(0)));
  for(auto _ : state)
    benchmark::DoNotOptimize(PMP::compute_face_neighborhoods(mesh));
  set_counters(state, mesh.number_of_faces());
}

template <typename Tag>
void BM_face_geometry(benchmark::State& state)
{
  Iteration_state s(int(state.range(0)));
  for(auto _ : state)
    fps::compute_face_geometry<Tag>(s.wm.triangles, s.wm.positions, s.geometry);
  set_counters(state, s.wm.triangles.size());
}

template <typename Tag>
void BM_feature_measure(benchmark::State& state)
{
  Iteration_state s(int(state.range(0)));
  for(auto _ : state)
    fps::compute_feature_measures<Tag>(s.neighborhoods.rows(), s.geometry.normals, s.measures);
  set_counters(state, s.wm.triangles.size());
}

template <typename Tag, PMP::Normal_filter filter>
void BM_normal_filter(benchmark::State& state)
{
  Iteration_state s(int(state.range(0)));
  for(auto _ : state)
    fps::filter_face_normals_pass<Tag>(filter, s.neighborhoods.rows(), s.geometry,
                                       PMP::Feature_preserving_smoothing_result{0, s.sigma},
                                       fps::Feature_side::NEAR_MEAN, // the default's feature side
                                       &s.measures, nullptr, s.targets);
  set_counters(state, s.wm.triangles.size());
}

// eqs. 4-5 with the faces weighed by their area to the power range(1) / 100 (100: the
// paper's A(T); 75: the default call's feature-weighted filter)
template <typename Tag>
void BM_vertex_update(benchmark::State& state)
{
  Iteration_state s(int(state.range(0)));
  fps::Vertex_update_weights weights;
  weights.area_exponent = double(state.range(1)) / 100.0;
  for(auto _ : state)
    benchmark::DoNotOptimize(fps::fit_vertices_to_targets<Tag>(s.wm.triangles, s.wm.positions, s.wm.is_fixed, s.wm.vertex_faces,
                                                                s.geometry, s.targets, s.new_positions, weights));
  set_counters(state, s.wm.triangles.size());
}

// the whole call with 10 iterations, setup (neighbourhoods, working arrays) included
template <typename Tag>
void BM_feature_preserving_smoothing_10(benchmark::State& state)
{
  const fpsmooth::Mesh& input = noisy_sphere(int(state.range(0)));
  for(auto _ : state)
  {
    state.PauseTiming();
    fpsmooth::Mesh mesh = input;
    state.ResumeTiming();
    PMP::feature_preserving_smoothing<Tag>(mesh, CGAL::parameters::number_of_iterations(10));
  }
  set_counters(state, input.number_of_faces());
}

// The memory bandwidth one thread gets here, as the yardstick for the blocks: STREAM's
// triad a = b + s c over three arrays of 32 M doubles (768 MB of traffic per pass).
void BM_stream_triad(benchmark::State& state)
{
  const std::size_t n = std::size_t(32) << 20;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for(auto _ : state)
  {
    for(std::size_t i = 0; i < n; ++i)
      a[i] = b[i] + 0.5 * c[i];
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(3 * n * sizeof(double)));
}
BENCHMARK(BM_stream_triad)->Unit(benchmark::kMillisecond);

using Seq = CGAL::Sequential_tag;
using Par = CGAL::Parallel_if_available_tag;
constexpr auto FW = PMP::Normal_filter::FEATURE_WEIGHTED;
constexpr auto MED = PMP::Normal_filter::ANGLE_MEDIAN;

// levels 5 and 7: 20 480 and 327 680 faces
#define FPS_SIZES ->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_neighborhoods<Seq>) FPS_SIZES;
BENCHMARK(BM_face_geometry<Seq>) FPS_SIZES;
BENCHMARK(BM_face_geometry<Par>) FPS_SIZES;
BENCHMARK(BM_feature_measure<Seq>) FPS_SIZES;
BENCHMARK(BM_feature_measure<Par>) FPS_SIZES;
BENCHMARK(BM_normal_filter<Seq, FW>) FPS_SIZES;
BENCHMARK(BM_normal_filter<Par, FW>) FPS_SIZES;
BENCHMARK(BM_normal_filter<Seq, MED>) FPS_SIZES;
BENCHMARK(BM_vertex_update<Seq>)->ArgsProduct({{5, 7}, {100, 75}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_vertex_update<Par>)->ArgsProduct({{5, 7}, {100, 75}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_feature_preserving_smoothing_10<Seq>) FPS_SIZES;
BENCHMARK(BM_feature_preserving_smoothing_10<Par>) FPS_SIZES;

} // namespace

BENCHMARK_MAIN();
