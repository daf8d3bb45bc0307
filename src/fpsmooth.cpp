// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fpsmooth: feature-preserving smoothing of triangle meshes from the command line.

#include "demo_cube.h"
#include "feature_output.h"
#include "filter_names.h"
#include "mesh_io.h"
#include "metrics.h"
#include "noise.h"
#include "smoothing_request.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <unistd.h>

#ifndef FPSMOOTH_VERSION
#define FPSMOOTH_VERSION "unknown"
#endif

namespace fs = std::filesystem;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace fpsmooth;

namespace {

// The smooth command's options: the library call, and what the tool does around it.
struct Smooth_options
{
  Smoothing_request request;
  unsigned int iterations = 30;
  std::string feature_out; // where to write s of the result as face colours, if anywhere
  std::string constrained_property, faces_property; // PLY properties that select vertices and faces
  Output_encoding encoding = Output_encoding::same;
  bool quiet = false;
};

// An iteration counter on stderr, only when stderr is a terminal and not silenced.
std::function<bool(double)> progress_printer(unsigned int iterations, bool quiet)
{
  if(quiet || !::isatty(STDERR_FILENO))
    return {};
  return [iterations](double fraction) {
    const unsigned int done = unsigned(std::lround(fraction * iterations));
    std::fprintf(stderr, "\riteration %u/%u", done, iterations);
    if(done == iterations)
      std::fprintf(stderr, "\n");
    return true;
  };
}

Smoothing_request request_of(const Smooth_options& o)
{
  Smoothing_request request = o.request;
  request.iterations = o.iterations;
  request.callback = progress_printer(o.iterations, o.quiet);
  return request;
}

PMP::Feature_preserving_smoothing_result smooth_copy(Working_copy& copy, const Smooth_options& o)
{
  return copy.triangles ? smooth(*copy.triangles, request_of(o)) : smooth(copy.mesh, request_of(o));
}

// A reporter that tells the user, on stderr, something about `path`.
std::function<void(const std::string&)> reporter(const std::string& path)
{
  return [path](const std::string& what) { std::cerr << "fpsmooth: " << path << ": " << what << "\n"; };
}

// Reading options that tell the user what had to be repaired in `path`.
Read_options reading(const std::string& path)
{
  Read_options options;
  options.report_repair = reporter(path);
  return options;
}

// The file `in` and the working copy the smoother changes. When the copy holds the
// file's points as they are (`copy.triangles`), `file.points` is released: the writer
// takes them, smoothed or not, from the copy.
struct Opened_mesh
{
  Mesh_file file;
  Working_copy copy;
};

Opened_mesh open_mesh(const std::string& in, Working_form form = Working_form::mesh)
{
  Opened_mesh opened{read_mesh_file(in), {}};
  opened.copy = make_working_copy(in, opened.file.points, opened.file.polygons, reporter(in), form);
  if(opened.copy.triangles)
    std::vector<Point>().swap(opened.file.points);
  return opened;
}

// Whether each item of the PLY element `element` ("vertex" or "face") of the file `in`
// has a non-zero value of its scalar property `name` (a selection MeshLab writes).
std::vector<bool> ply_selection(const Opened_mesh& opened, const std::string& in, std::size_t element,
                                const std::string& name)
{
  const Ply_element& e = opened.file.ply->elements[element];
  const std::size_t p = e.find(name);
  if(p == e.properties.size() || e.properties[p].is_list)
    throw File_error(in, "has no scalar " + e.name + " property '" + name + "'");
  std::vector<bool> selected(e.count);
  for(std::size_t i = 0; i < e.count; ++i)
    selected[i] = e.value(i, p) != 0;
  return selected;
}

// Constrains the vertices and picks the faces the options name by their PLY properties.
void select_from_file(const Opened_mesh& opened, const std::string& in, const Smooth_options& o,
                      Smoothing_request& request)
{
  if(!o.constrained_property.empty())
    request.constrained_vertices = working_vertex_selection(
      opened.copy, ply_selection(opened, in, opened.file.ply->vertex_element, o.constrained_property));
  if(!o.faces_property.empty())
    request.faces =
      working_face_selection(opened.copy, ply_selection(opened, in, opened.file.ply->face_element, o.faces_property));
}

void write_result(const Opened_mesh& opened, const std::string& out, bool triangulate,
                  Output_encoding encoding = Output_encoding::same)
{
  Write_options options;
  options.triangles = triangulate;
  options.encoding = encoding;
  options.report_loss = reporter(out);
  write_mesh_file_atomically(opened.file, opened.copy, out, options);
}

bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(fs::exists(b, ec) && fs::equivalent(a, b, ec))
    return true;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

int run_smooth(const std::string& in, const std::string& out, bool in_place, bool triangulate,
               const Smooth_options& o)
{
  if(same_file(in, out) && !in_place)
    throw Usage_error(out + ": is the input file; pass --in-place to overwrite it");
  check_output_path(out);
  if((!o.constrained_property.empty() || !o.faces_property.empty()) && lower_extension(in) != ".ply")
    throw Usage_error(in + ": --constrained-vertices and --faces name PLY properties; the input is not a PLY file");
  if(!o.feature_out.empty())
  {
    if(same_file(o.feature_out, out) || same_file(o.feature_out, in))
      throw Usage_error(o.feature_out + ": --feature-out must be a file of its own");
    check_face_values_path(o.feature_out);
  }
  // a clean triangle file is smoothed as flat arrays when nothing needs the mesh
  const bool needs_mesh = !o.faces_property.empty() || o.request.sharp_angle || !o.feature_out.empty();
  Opened_mesh opened = open_mesh(in, needs_mesh ? Working_form::mesh : Working_form::triangles_if_clean);
  Smooth_options selected = o;
  select_from_file(opened, in, o, selected.request);
  const std::size_t triangles = number_of_triangles(opened.copy, opened.file.polygons);
  if(!writer_reads_file_faces(opened.file, opened.copy, out)) // the PLY keeps its own face element
    opened.file.polygons = Polygons();
  const auto result = smooth_copy(opened.copy, selected);
  write_result(opened, out, triangulate, o.encoding);
  if(!o.feature_out.empty())
    write_face_values(opened.copy.mesh, measure_features(opened.copy.mesh).values, o.feature_out);
  if(!o.quiet)
  {
    std::cerr << "smoothed " << triangles << " faces in " << result.iterations << " iterations";
    const auto filter = o.request.filter.value_or(PMP::Normal_filter::FEATURE_WEIGHTED);
    if(filter == PMP::Normal_filter::FEATURE_WEIGHTED)
      std::cerr << ", sigma " << std::setprecision(17) << result.sigma;
    if(result.nearest_normal_rerun)
      std::cerr << ", the correlation stop ended the near mean's loop (rerun from the input with the nearest normal)";
    if(result.high_noise_guidance > 0)
      std::cerr << ", guidance normals " << std::setprecision(3) << result.high_noise_guidance
                << " of the feature side (high noise)";
    if(result.feature_tail_ratio > 0)
      std::cerr << ", feature tail ratio " << std::setprecision(3) << result.feature_tail_ratio << " rising "
                << result.feature_tail_rise
                << (result.curved_surface_rerun ? " (a smoothly curved surface: rerun from the input at the curved-surface sigma)"
                    : result.flat_patch_rerun   ? " (flat patches at a few sharp edges: rerun from the input with 3 vertex steps)"
                                                : "");
    if(result.low_pass_steps > 0)
      std::cerr << ", " << result.low_pass_steps << " low-pass steps (scored better than the rerun's result)";
    if(filter == PMP::Normal_filter::BILATERAL || filter == PMP::Normal_filter::GUIDED)
      std::cerr << ", spatial sigma " << std::setprecision(17) << result.spatial_sigma << ", range sigma "
                << result.range_sigma;
    if(std::isfinite(result.displacement_bound))
      std::cerr << ", displacement bound " << std::setprecision(6) << result.displacement_bound;
    if(std::isfinite(result.rms_displacement_bound))
      std::cerr << ", rms displacement bound " << std::setprecision(6) << result.rms_displacement_bound;
    if(result.bounds_raised)
      std::cerr << ", bounds raised by half (the residual still white where the estimate was taken away)";
    if(result.residual_correlation != 0)
      std::cerr << ", residual correlation " << std::setprecision(3) << result.residual_correlation;
    if(result.folded_faces > 0)
      std::cerr << ", " << result.folded_faces << " folded faces untangled";
    if(result.iterations > 0 && !result.moved_vertices())
      std::cerr << ", every move taken back (what the estimate read is the surface's own shape)";
    if(result.curvature_flow_steps > 0)
      std::cerr << (result.iterations > 0 && result.rms_displacement_bound > 0
                      ? ", the loops' result too coarse for its creases, replaced by "
                      : ", every move of the loops taken back, then ")
                << result.curvature_flow_steps << " steps of the curvature-flow fallback from the input";
    if(result.thin_sheet_faired_vertices > 0)
      std::cerr << ", " << result.thin_sheet_faired_vertices
                << " vertices by thin sheets and beside them faired from the input (the loops moved them beyond the noise)";
    if(result.volume_restoration_offset != 0)
      std::cerr << ", every vertex moved by " << std::setprecision(6) << result.volume_restoration_offset
                << " along its normal to restore the input's enclosed volume";
    if(result.noise_level > 0 || (result.iterations == 0 && o.iterations > 0))
    {
      std::cerr << " (estimated noise level " << std::setprecision(6) << result.noise_level;
      if(result.residual_noise_level > 0)
        std::cerr << ", " << result.residual_noise_level << " read on the result";
      std::cerr << ")";
    }
    std::cerr << " -> " << out << "\n";
  }
  return 0;
}

int run_noise(const std::string& in, const std::string& out, double level, std::uint64_t seed,
              const std::string& direction, bool triangulate)
{
  if(same_file(in, out))
    throw Usage_error(out + ": is the input file; write the noisy mesh elsewhere");
  check_output_path(out);
  Opened_mesh opened = open_mesh(in);
  Mesh& mesh = opened.copy.mesh;
  add_gaussian_noise(mesh, level, mean_edge_length(mesh), seed,
                     direction == "random" ? Noise_direction::RANDOM : Noise_direction::NORMAL);
  write_result(opened, out, triangulate);
  return 0;
}

int run_histogram(const std::string& in, const std::string& out)
{
  if(same_file(in, out))
    throw Usage_error(out + ": is the input file");
  check_output_folder(out);
  const Mesh mesh = read_triangle_mesh(in, reading(in));
  const Face_feature_measures measures = measure_features(mesh);
  write_histogram_svg(measures.values, measures.automatic_sigma, out);
  return 0;
}

int run_compare(const std::string& reference, const std::string& result, bool json)
{
  const Mesh a = read_triangle_mesh(reference, reading(reference));
  const Mesh b = read_triangle_mesh(result, reading(result));
  Comparison c;
  try
  {
    c = compare_meshes(a, b);
  }
  catch(const std::invalid_argument& e)
  {
    throw File_error(result, std::string("cannot be compared with ") + reference + ": " + e.what());
  }
  std::cout << (json ? to_json(c) + "\n" : to_text(c));
  return 0;
}

void print_demo_row(const std::string& name, const Comparison& c, double seconds)
{
  std::printf("%-10s %10.3f %12.4f %14.5f %12.5f %9.3f\n", name.c_str(), c.mean_normal_angle_degrees,
              c.ev_per_edge, c.hausdorff_per_diagonal, c.volume_change ? *c.volume_change : 0.0, seconds);
}

int run_demo(const std::string& dir)
{
  std::error_code ec;
  fs::create_directories(dir, ec);
  if(!fs::is_directory(dir))
    throw File_error(dir, "cannot create the demo folder");
  const Mesh cube = make_grid_cube(16);
  Mesh noisy = cube;
  add_gaussian_noise(noisy, 0.3, median_edge_length(cube), 1, Noise_direction::NORMAL);
  write_mesh_atomically(cube, (fs::path(dir) / "cube.off").string());
  write_mesh_atomically(noisy, (fs::path(dir) / "cube_noisy.off").string());

  std::printf("Fig. 1 of the paper: a 16 x 16 x 16 cube (%zu triangles), 0.3 median-edge-length noise\n"
              "along the vertex normals (seed 1), 30 iterations of each filter. Errors against the clean cube:\n\n",
              std::size_t(cube.num_faces()));
  std::printf("%-10s %10s %12s %14s %12s %9s\n", "filter", "angle(deg)", "Ev/edge", "Hausdorff/diag",
              "volume chg", "time(s)");
  print_demo_row("noisy", compare_meshes(cube, noisy), 0);
  for(const char* name : {"feature", "mean", "median", "nearest"})
  {
    Mesh mesh = noisy;
    Smooth_options o;
    o.request.filter = fpsmooth::filter_names().at(name);
    o.quiet = true;
    const auto start = std::chrono::steady_clock::now();
    smooth(mesh, request_of(o));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_demo_row(name, compare_meshes(cube, mesh), seconds);
    write_mesh_atomically(mesh, (fs::path(dir) / (std::string("cube_") + name + ".off")).string());
  }
  std::printf("\nmeshes written to %s/\n", dir.c_str());
  return 0;
}

// A number option's check: finite (NaN and infinity refused, whatever the bounds) and
// within [lowest, highest], or above `lowest` when `open_below`; the message says so in
// words a user reads ("must be a positive number", "must be between 0 and 180").
CLI::Validator finite_number(double lowest, double highest = std::numeric_limits<double>::max(),
                             bool open_below = false)
{
  auto text = [](double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  };
  std::string wanted;
  if(highest == std::numeric_limits<double>::max())
    wanted = open_below && lowest == 0 ? "a positive number" : lowest == 0 ? "a non-negative number"
                                                                          : "a number of at least " + text(lowest);
  else
    wanted = "a number between " + text(lowest) + " and " + text(highest);
  return CLI::Validator(
    [=](std::string& value) -> std::string {
      double x = 0;
      std::size_t used = 0;
      try
      {
        x = std::stod(value, &used);
      }
      catch(const std::exception&)
      {
        used = 0;
      }
      const bool in_range = used == value.size() && std::isfinite(x) && x <= highest &&
                            (open_below ? x > lowest : x >= lowest);
      return in_range ? std::string() : "must be " + wanted + ", not '" + value + "'";
    },
    wanted);
}

CLI::App* add_smooth_command(CLI::App& app, std::function<int()>& command)
{
  auto* smooth = app.add_subcommand("smooth", "smooth a mesh, keeping its sharp features");
  smooth->footer("OUT keeps IN's vertices in order and its faces (polygons too) as written; only positions change. "
                 "Written in IN's format, it keeps everything else: every PLY element and property (colours, "
                 "quality, texture coordinates, custom properties), comments and binary or ASCII encoding; every "
                 "OBJ line (vt, vn, v/vt/vn faces, groups, materials, vertex colours); OFF colours, texture "
                 "coordinates and comments; the binary STL header and attribute bytes or the ASCII solid names. "
                 "Stored normals are recomputed. Repairs of non-manifold input happen on a working copy only.");
  struct Arguments
  {
    Smooth_options options;
    std::string in, out, filter = "feature";
    std::string encoding;
    bool in_place = false, triangulate = false, unbounded = false, rms_unbounded = false, count_untangling = false,
         no_correlation_stop = false, no_low_pass = false, no_rerun_at_iteration_limit = false,
         rms_as_distances = false, nearest_normal = false, no_bound_raise = false,
         correlation_over_thin_sheets = false, tangential_along_features = false, no_curvature_flow = false,
         no_thin_sheet_fairing = false, no_high_noise_guidance = false, no_volume_restoration = false;
  };
  auto a = std::make_shared<Arguments>();
  Smooth_options& so = a->options;
  Smoothing_request& sr = so.request;
  sr.threads = 0;
  smooth->add_option("IN", a->in, "input mesh (.off, .obj, .ply, .stl)")->required();
  smooth->add_option("OUT", a->out, "output mesh; its extension sets the format")->required();
  smooth->add_option("--filter", a->filter, "normal filter")->check(CLI::IsMember(fpsmooth::filter_names()))
    ->capture_default_str();
  smooth->add_option("--iterations", so.iterations, "normal-filter passes")->check(CLI::Range(1u, 1000000u))
    ->capture_default_str();
  smooth->add_option("--sigma", sr.sigma, "sigma of the feature weight (default: automatic)")
    ->check(finite_number(0, std::numeric_limits<double>::max(), true));
  smooth->add_option("--vertex-steps", sr.vertex_steps,
                     "vertex-update steps per normal pass (default: 10 for guided, 1 for the others)")
    ->check(CLI::Range(1u, 1000u));
  smooth->add_option("--normal-passes", sr.normal_passes,
                     "normal-filter passes before each vertex update (default: 2 for feature, 1 for the others)")
    ->check(CLI::Range(1u, 1000u));
  smooth->add_option("--tangential", sr.tangential,
                     "tangential smoothing after each vertex update (default 0.02; 0 is the paper's update)")
    ->check(finite_number(0, 1));
  smooth->add_option("--noise-corrections", sr.noise_corrections,
                     "rounds of the residual-noise correction of the automatic bounds: the noise level read on the "
                     "result, times --surface-reading, is taken for the clean surface's and subtracted in quadrature "
                     "(default 4; 0: none)")
    ->check(CLI::Range(0u, 10u));
  smooth->add_option("--surface-reading", sr.clean_surface_reading,
                     "how many times the noise level read on the result the residual-noise correction takes for "
                     "the clean surface's (default 1.5; larger values leave more of a coarse, curved mesh as it is)")
    ->check(finite_number(0, 10));
  auto* correlation_stop =
    smooth->add_option("--correlation-stop", sr.correlation_stop,
                       "stop after the first iteration whose residual correlation (of neighbouring vertices' "
                       "displacements along the normals, -0.5 to 1) reaches this (default 0: what the loop took "
                       "away is white noise no more)")
      ->check(finite_number(-1, 1));
  smooth->add_flag("--no-correlation-stop", a->no_correlation_stop,
                   "no residual correlation stop: run until the root mean square bound or --iterations")
    ->excludes(correlation_stop);
  smooth->add_option("--curved-sigma-factor", sr.curved_surface_sigma_factor,
                     "when the correlation stop ended the loop, or it ran every iteration short of the root mean "
                     "square bound, on a smoothly curved surface (feature tail ratio between 3 and 12: no crisp creases; its "
                     "95th percentile at most 100 times its 90th), run again from the input with this multiple of the "
                     "automatic sigma; where that rise is above 100 (flat patches at a few sharp edges), with 3 "
                     "vertex-update steps per iteration instead (default 2; 1: neither rerun)")
    ->check(finite_number(1, 100));
  smooth->add_flag("--no-low-pass", a->no_low_pass,
                   "in that rerun, do not weigh the low-pass filter (Taubin's lambda|mu, its steps chosen by an "
                   "estimate of its normal error) against the rerun's result by generalised cross-validation");
  smooth->add_flag("--no-rerun-at-iteration-limit", a->no_rerun_at_iteration_limit,
                   "the curved-surface rerun only where the correlation stop ended the loop, not where it ran "
                   "every iteration short of the root mean square bound");
  smooth->add_flag("--no-bound-raise", a->no_bound_raise,
                   "do not raise the automatic bounds by half where the root mean square bound stops a loop whose "
                   "residual is still white and whose result reads less than a quarter of the estimated noise "
                   "(the estimate read the noise low, as under noise in random directions)");
  smooth->add_flag("--correlation-over-thin-sheets", a->correlation_over_thin_sheets,
                   "the residual correlation counts the faces by thin sheets too (by default it leaves out every "
                   "face beside one whose neighbourhood holds normals more than 134 degrees apart, the two sides "
                   "of a part thinner than it, while those are at most half of the faces)");
  smooth->add_flag("--no-curvature-flow", a->no_curvature_flow,
                   "where the loops take every move back from an input the estimate reads noise on, or leave "
                   "a result too coarse for its creases that still reads a quarter of that noise, keep what they "
                   "did (by default the curvature-flow fallback then runs an implicit mean curvature flow from "
                   "the input until what it takes away turns correlated or the vertices moved by twice the "
                   "estimated noise level, unless its first step's residual is not white)");
  smooth->add_flag("--no-thin-sheet-fairing", a->no_thin_sheet_fairing,
                   "keep the loops' result by thin sheets (by default, where the vertices of the faces whose "
                   "neighbourhood holds normals more than 134 degrees apart moved, as a group, farther from the "
                   "input than the displacement bound, they and their neighbours go back to the input and one "
                   "implicit curvature-flow step fairs them, every other vertex held, until they moved by the root "
                   "mean square bound)");
  smooth->add_flag("--no-volume-restoration", a->no_volume_restoration,
                   "keep the enclosed volume the loops left on a closed mesh (by default, where they moved its "
                   "vertices, every vertex then moves along its normal by the one distance that gives the result "
                   "the input's enclosed volume, at most the root mean square bound; not after the curvature-flow "
                   "fallback)");
  smooth->add_flag("--no-high-noise-guidance", a->no_high_noise_guidance,
                   "keep the near mean on the feature side at every noise level (by default, where the estimated "
                   "noise level is above 0.3 mean edge lengths, each face's guidance normal takes its place, "
                   "wholly from 0.31 on: the mean normal of the most consistent patch around the face, as in the "
                   "guided filter)");
  smooth->add_flag("--tangential-along-features", a->tangential_along_features,
                   "the tangential smoothing keeps to the features: a vertex beside a crease moves along it "
                   "rather than across it, a corner hardly moves (by default it moves anywhere orthogonal to the "
                   "mean normal; less error, but a few more faces folded near creases)");
  smooth->add_flag("--nearest-normal", a->nearest_normal,
                   "blend the mean with the paper's nearest normal (eq. 9), not the near mean (the mean normal of "
                   "the nearest third of the neighbourhood; where the correlation stop ends its loop, the call "
                   "runs again from the input with the nearest normal)");
  smooth->add_flag("--rms-as-distances", a->rms_as_distances,
                   "the automatic root mean square bound measures the vertices' whole moves, not their moves "
                   "along the normals as the noise estimate reads the noise (more error under noise in random "
                   "directions)");
  smooth->add_option("--untangle", sr.fold_untangling,
                     "tangential smoothing at faces folded against their neighbours, whose targets become their "
                     "neighbours' (default 0.25; 0: none, the paper's update)")
    ->check(finite_number(0, 1));
  smooth->add_option("--vertex-area-exponent", sr.vertex_area_exponent,
                     "the vertex update weighs each face by its area to this power (default 0.75 for feature, "
                     "1 for the other filters; 1: the paper's update, 0: every face alike)")
    ->check(finite_number(0, 1));
  smooth->add_option("--spatial-sigma", sr.spatial_sigma,
                     "sigma of the bilateral and guided filters' centroid-distance weight (default: automatic)")
    ->check(finite_number(0, std::numeric_limits<double>::max(), true));
  smooth->add_option("--range-sigma", sr.range_sigma,
                     "sigma of the bilateral and guided filters' normal-difference weight (default: automatic for "
                     "bilateral, 0.35 for guided)")
    ->check(finite_number(0, std::numeric_limits<double>::max(), true));
  auto* bound = smooth->add_option("--displacement-bound", sr.displacement_bound,
                                   "no vertex moves farther than this from its input position (default: 4 x the "
                                   "noise level estimated from the input; a clean mesh stays as it is)")
                  ->check(finite_number(0));
  auto* rms_bound =
    smooth->add_option("--rms-displacement-bound", sr.rms_displacement_bound,
                       "stop once the vertices' root mean square distance from their input positions reaches this "
                       "(default: 1.5 x the noise level estimated from the input; none when --displacement-bound "
                       "is given)")
      ->check(finite_number(0));
  auto* rms_unbounded = smooth->add_flag("--rms-unbounded", a->rms_unbounded,
                                         "no root mean square displacement bound (the vertex bound alone)")
                          ->excludes(rms_bound);
  smooth->add_flag("--unbounded", a->unbounded,
                   "let vertices move freely, as in the paper (no displacement bound of either kind)")
    ->excludes(bound)
    ->excludes(rms_bound)
    ->excludes(rms_unbounded);
  smooth->add_flag("--count-untangling-in-bounds", a->count_untangling,
                   "the displacement bounds count the fold untangling's moves too (by default they leave them out, "
                   "up to the vertex bound)");
  smooth->add_option("--tolerance", sr.tolerance,
                     "stop when no vertex moves more than this many mean edge lengths (default 0: run every iteration)")
    ->check(finite_number(0));
  smooth->add_option("--sharp-angle", sr.sharp_angle, "keep edges sharper than this dihedral angle (degrees) as constraints")
    ->check(finite_number(0, 180));
  smooth->add_option("--feature-out", so.feature_out,
                     "also write the result with its feature measure s per face: .ply (face colours and "
                     "'quality') or .vtk (cell data)");
  smooth->add_option("--constrained-vertices", so.constrained_property,
                     "keep fixed the vertices whose PLY vertex property PROPERTY is non-zero (a MeshLab selection "
                     "or quality)")
    ->option_text("PROPERTY");
  smooth->add_option("--faces", so.faces_property,
                     "smooth only the faces whose PLY face property PROPERTY is non-zero; the others stay as they are")
    ->option_text("PROPERTY");
  smooth->add_option("--threads", sr.threads, "worker threads (0: all cores, 1: sequential)")
    ->check(CLI::Range(0, 1024))->capture_default_str();
  smooth->add_option("--encoding", a->encoding,
                     "encoding of a PLY or STL output (default: the input's; for a PLY from another format, binary)")
    ->check(CLI::IsMember({"ascii", "binary"}));
  smooth->add_flag("--in-place", a->in_place, "allow OUT to be IN");
  smooth->add_flag("--triangulate", a->triangulate,
                   "write triangles: polygons come out as the triangles they were smoothed as (default: the "
                   "input's polygons, with their new positions)");
  smooth->add_flag("--quiet", so.quiet, "no progress or summary on stderr");
  smooth->callback([a, &command] {
    a->options.request.filter = fpsmooth::filter_names().at(a->filter);
    if(a->unbounded)
      a->options.request.displacement_bound = std::numeric_limits<double>::infinity();
    if(a->count_untangling)
      a->options.request.count_untangling_in_bounds = true;
    if(a->rms_unbounded)
      a->options.request.rms_displacement_bound = std::numeric_limits<double>::infinity();
    if(a->no_correlation_stop)
      a->options.request.correlation_stop = std::numeric_limits<double>::infinity();
    if(a->no_low_pass)
      a->options.request.curved_surface_low_pass = false;
    if(a->no_rerun_at_iteration_limit)
      a->options.request.curved_surface_rerun_at_iteration_limit = false;
    if(a->rms_as_distances)
      a->options.request.rms_bound_along_normals = false;
    if(a->nearest_normal)
      a->options.request.near_mean = false;
    if(a->no_bound_raise)
      a->options.request.white_residual_bound_raise = false;
    if(a->correlation_over_thin_sheets)
      a->options.request.correlation_leaves_out_thin_sheets = false;
    if(a->no_curvature_flow)
      a->options.request.curvature_flow_fallback = false;
    if(a->no_thin_sheet_fairing)
      a->options.request.thin_sheet_fairing = false;
    if(a->no_high_noise_guidance)
      a->options.request.high_noise_guidance = false;
    if(a->no_volume_restoration)
      a->options.request.volume_restoration = false;
    if(a->tangential_along_features)
      a->options.request.tangential_along_features = true;
    if(!a->encoding.empty())
      a->options.encoding = a->encoding == "ascii" ? Output_encoding::ascii : Output_encoding::binary;
    command = [a] { return run_smooth(a->in, a->out, a->in_place, a->triangulate, a->options); };
  });
  return smooth;
}

CLI::App* add_noise_command(CLI::App& app, std::function<int()>& command)
{
  auto* noise = app.add_subcommand("noise", "add Gaussian noise of a given level (in mean edge lengths)");
  struct Arguments
  {
    std::string in, out, direction = "normal";
    double level = 0;
    std::uint64_t seed = 1;
    bool triangulate = false;
  };
  auto a = std::make_shared<Arguments>();
  noise->add_option("IN", a->in, "input mesh")->required();
  noise->add_option("OUT", a->out, "noisy output mesh")->required();
  noise->add_option("--level", a->level, "standard deviation in mean edge lengths")->required()
    ->check(finite_number(0, 100));
  noise->add_option("--seed", a->seed, "random seed")->capture_default_str();
  noise->add_option("--direction", a->direction, "along the vertex normal or in a random direction")
    ->check(CLI::IsMember({"normal", "random"}))->capture_default_str();
  noise->add_flag("--triangulate", a->triangulate, "write triangles instead of the input's polygons");
  noise->callback([a, &command] {
    command = [a] { return run_noise(a->in, a->out, a->level, a->seed, a->direction, a->triangulate); };
  });
  return noise;
}

CLI::App* add_compare_command(CLI::App& app, std::function<int()>& command)
{
  auto* compare = app.add_subcommand("compare", "error metrics of RESULT against REFERENCE (faces matched by index)");
  struct Arguments
  {
    std::string reference, result;
    bool json = false;
  };
  auto a = std::make_shared<Arguments>();
  compare->add_option("REFERENCE", a->reference, "ground-truth mesh")->required();
  compare->add_option("RESULT", a->result, "mesh to evaluate, with the same faces")->required();
  compare->add_flag("--json", a->json, "print one JSON object");
  compare->callback([a, &command] { command = [a] { return run_compare(a->reference, a->result, a->json); }; });
  return compare;
}

CLI::App* add_histogram_command(CLI::App& app, std::function<int()>& command)
{
  auto* histogram = app.add_subcommand("histogram", "draw the histogram of the feature measure s of a mesh "
                                                  "with the automatic sigma marked (the paper's Fig. 4)");
  struct Arguments
  {
    std::string in, out;
  };
  auto a = std::make_shared<Arguments>();
  histogram->add_option("IN", a->in, "mesh")->required();
  histogram->add_option("OUT", a->out, "histogram image (.svg)")->required();
  histogram->callback([a, &command] { command = [a] { return run_histogram(a->in, a->out); }; });
  return histogram;
}

CLI::App* add_demo_command(CLI::App& app, std::function<int()>& command)
{
  auto* demo = app.add_subcommand("demo", "smooth the paper's noisy cube with every filter and print the errors");
  auto dir = std::make_shared<std::string>("fpsmooth-demo");
  demo->add_option("DIR", *dir, "folder for the meshes")->capture_default_str();
  demo->callback([dir, &command] { command = [dir] { return run_demo(*dir); }; });
  return demo;
}

// Runs the chosen command; usage errors exit 1, file errors and failures 2.
int run_command(const std::function<int()>& command)
{
  try
  {
    return command();
  }
  catch(const Usage_error& e)
  {
    std::cerr << "fpsmooth: " << e.what() << "\n";
    return 1;
  }
  catch(const std::exception& e) // File_error included: its message names the file
  {
    const bool file_error = dynamic_cast<const File_error*>(&e) != nullptr;
    std::cerr << "fpsmooth: " << (file_error ? "" : "error: ") << e.what() << "\n";
    return 2;
  }
}

} // namespace

int main(int argc, char** argv)
{
  install_interrupt_cleanup();
  CLI::App app{"fpsmooth: feature-preserving smoothing (denoising) of triangle meshes", "fpsmooth"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("fpsmooth ") + FPSMOOTH_VERSION);
  std::function<int()> command;
  add_smooth_command(app, command);
  add_noise_command(app, command);
  add_compare_command(app, command);
  add_histogram_command(app, command);
  add_demo_command(app, command);
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  return run_command(command);
}
