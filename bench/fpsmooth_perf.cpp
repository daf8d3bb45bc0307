// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fpsmooth_perf: the CGAL half of the benchmarks (bench/performance.py times with it, one
// measurement per process so that the driver reads each one's peak memory on its own;
// bench/quality.py runs CGAL's smoothing functions with it as peers).
//   fpsmooth_perf subdivide IN OUT LEVELS   Loop-subdivides IN LEVELS times (CGAL's
//                                           Subdivision_method_3), writes OUT
//   fpsmooth_perf run MESH METHOD N THREADS reads MESH, runs METHOD for N iterations
//                                           with THREADS TBB threads, writes it next to
//                                           MESH, prints one JSON line of seconds
//   fpsmooth_perf read_write MESH           times the tool's reading of MESH, its working
//                                           copy and its writing (as it is, then in ASCII),
//                                           prints one JSON line
//   fpsmooth_perf smooth IN OUT METHOD N [TIME]  runs METHOD for N iterations on IN,
//                                           sequentially, and writes OUT
// METHOD: feature (this package's default call), paper (the paper's method: one
// filter pass per vertex update), smooth_shape (CGAL's mean-curvature
// flow, time step TIME, 1e-4 by default) or angle_and_area (CGAL's
// angle_and_area_smoothing with its defaults).
#include "mesh_io.h"
#include "working_copy.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Real_timer.h>
#include <CGAL/subdivision_method_3.h>

#include <tbb/global_control.h>

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <iostream>
#include <string>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

int subdivide(const std::string& in, const std::string& out, unsigned int levels)
{
  fpsmooth::Mesh mesh = fpsmooth::read_triangle_mesh(in);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  fpsmooth::write_mesh_atomically(mesh, out);
  std::cout << "{\"faces\": " << mesh.number_of_faces() << "}" << std::endl;
  return 0;
}

// Runs `method` on `mesh`; false for an unknown method.
template <typename ConcurrencyTag>
bool smooth_by(fpsmooth::Mesh& mesh, const std::string& method, unsigned int iterations, double time_step)
{
  if(method == "feature")
    PMP::feature_preserving_smoothing<ConcurrencyTag>(mesh, CGAL::parameters::number_of_iterations(iterations));
  else if(method == "paper")
    PMP::feature_preserving_smoothing<ConcurrencyTag>(
      mesh, PMP::denoising_parameters::number_of_iterations(iterations).normal_filter_iterations(1).tangential_smoothing(0.0).fold_untangling(0.0).near_mean(false).vertex_area_exponent(1.0));
  else if(method == "smooth_shape")
    PMP::smooth_shape(mesh, time_step, CGAL::parameters::number_of_iterations(iterations));
  else if(method == "angle_and_area")
    PMP::angle_and_area_smoothing(mesh, CGAL::parameters::number_of_iterations(iterations));
  else
  {
    std::cerr << "unknown method " << method << std::endl;
    return false;
  }
  return true;
}

int smooth(const std::string& in, const std::string& out, const std::string& method, unsigned int iterations,
           double time_step)
{
  fpsmooth::Mesh mesh = fpsmooth::read_triangle_mesh(in);
  if(!smooth_by<CGAL::Sequential_tag>(mesh, method, iterations, time_step))
    return 1;
  fpsmooth::write_mesh_atomically(mesh, out);
  return 0;
}

int run(const std::string& path, const std::string& method, unsigned int iterations, int threads)
{
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  CGAL::Real_timer timer;
  timer.start();
  fpsmooth::Mesh mesh = fpsmooth::read_triangle_mesh(path);
  const double read = timer.time();
  timer.reset();
  if(!smooth_by<CGAL::Parallel_if_available_tag>(mesh, method, iterations, 1e-4))
    return 1;
  const double smoothing = timer.time();
  timer.reset();
  const std::string out = path + "." + method + ".ply";
  fpsmooth::write_mesh_atomically(mesh, out);
  const double write = timer.time();
  std::remove(out.c_str());
  std::printf("{\"faces\": %zu, \"read\": %.6f, \"smooth\": %.6f, \"write\": %.6f}\n", std::size_t(mesh.number_of_faces()),
              read, smoothing, write);
  return 0;
}

// The tool's reading, working copy and writing of `path`, each timed: a file read into
// its record, its flat triangle copy, the record written back next to it.
int read_write(const std::string& path)
{
  CGAL::Real_timer timer;
  timer.start();
  const fpsmooth::Mesh_file file = fpsmooth::read_mesh_file(path);
  const double read = timer.time();
  timer.reset();
  const fpsmooth::Working_copy copy =
    fpsmooth::make_working_copy(path, file.points, file.polygons, {}, fpsmooth::Working_form::triangles_if_clean);
  const double working_copy = timer.time();
  timer.reset();
  const std::string out = path + ".written.ply";
  fpsmooth::write_mesh_file_atomically(file, copy, out, {});
  const double write = timer.time();
  timer.reset();
  fpsmooth::Write_options ascii;
  ascii.encoding = fpsmooth::Output_encoding::ascii;
  fpsmooth::write_mesh_file_atomically(file, copy, out, ascii);
  const double write_ascii = timer.time();
  const double ascii_mb = double(std::filesystem::file_size(out)) / 1e6;
  std::remove(out.c_str());
  std::printf("{\"faces\": %zu, \"read\": %.6f, \"copy\": %.6f, \"write\": %.6f, \"write_ascii\": %.6f, "
              "\"ascii_mb\": %.3f}\n",
              file.polygons.size(), read, working_copy, write, write_ascii, ascii_mb);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const std::string command = argc > 1 ? argv[1] : "";
    if(command == "subdivide" && argc == 5)
      return subdivide(argv[2], argv[3], unsigned(std::stoul(argv[4])));
    if(command == "run" && argc == 6)
      return run(argv[2], argv[3], unsigned(std::stoul(argv[4])), std::stoi(argv[5]));
    if(command == "read_write" && argc == 3)
      return read_write(argv[2]);
    if(command == "smooth" && (argc == 6 || argc == 7))
      return smooth(argv[2], argv[3], argv[4], unsigned(std::stoul(argv[5])), argc == 7 ? std::stod(argv[6]) : 1e-4);
  }
  catch(const std::exception& e)
  {
    std::cerr << "fpsmooth_perf: " << e.what() << std::endl;
    return 2;
  }
  std::cerr << "usage: fpsmooth_perf subdivide IN OUT LEVELS | run MESH METHOD N THREADS | read_write MESH | smooth IN OUT "
               "METHOD N [TIME]\n"
               "  METHOD: feature, paper, smooth_shape or angle_and_area" << std::endl;
  return 1;
}
