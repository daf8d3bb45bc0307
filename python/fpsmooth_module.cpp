// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module fpsmooth._fpsmooth: the header-only library and the tool's noise and
// metrics on numpy arrays. Arrays are checked here and copied into a CGAL::Surface_mesh
// whose vertex i is row i of V and whose face j is row j of F, the mesh the tool builds
// from a file with the same rows, so the results are the tool's.

#include "feature_output.h"
#include "filter_names.h"
#include "metrics.h"
#include "noise.h"
#include "smoothing_request.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
namespace PMP = CGAL::Polygon_mesh_processing;
using fpsmooth::Mesh;

namespace {

// V as rows of doubles: a 2-D float array of 3 columns, every value finite.
std::vector<double> checked_vertices(const py::array& v, const char* name)
{
  if(v.dtype().kind() != 'f')
    throw py::type_error(std::string(name) + " must be a float array (float32 or float64), not " +
                         std::string(py::str(v.dtype())));
  if(v.ndim() != 2 || v.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (n, 3), not " +
                          std::string(py::str(py::cast(std::vector<py::ssize_t>(v.shape(), v.shape() + v.ndim())))));
  const auto rows = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  std::vector<double> values(rows.data(), rows.data() + rows.size());
  for(std::size_t i = 0; i < values.size(); ++i)
    if(!std::isfinite(values[i]))
      throw py::value_error(std::string(name) + " has a non-finite coordinate (row " + std::to_string(i / 3) + ")");
  return values;
}

// F as rows of vertex indices: a 2-D integer array of 3 columns, each in [0, n), no
// row repeating an index.
std::vector<std::int64_t> checked_faces(const py::array& f, std::size_t vertex_count)
{
  if(f.dtype().kind() != 'i' && f.dtype().kind() != 'u')
    throw py::type_error("F must be an integer array, not " + std::string(py::str(f.dtype())));
  if(f.ndim() != 2 || f.shape(1) != 3)
    throw py::value_error("F must have shape (m, 3): triangles");
  const auto rows = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(f);
  std::vector<std::int64_t> values(rows.data(), rows.data() + rows.size());
  for(std::size_t i = 0; i < values.size(); ++i)
    if(values[i] < 0 || std::uint64_t(values[i]) >= vertex_count)
      throw py::value_error("F row " + std::to_string(i / 3) + " has index " + std::to_string(values[i]) +
                            ", outside [0, " + std::to_string(vertex_count) + ")");
  for(std::size_t t = 0; t < values.size() / 3; ++t)
    if(values[3 * t] == values[3 * t + 1] || values[3 * t + 1] == values[3 * t + 2] ||
       values[3 * t] == values[3 * t + 2])
      throw py::value_error("F row " + std::to_string(t) + " repeats a vertex");
  return values;
}

// The surface mesh of V and F; raises ValueError where a face cannot join the mesh
// (a non-manifold edge or vertex, or an orientation opposite to its neighbours').
Mesh mesh_of(const std::vector<double>& v, const std::vector<std::int64_t>& f)
{
  Mesh mesh;
  mesh.reserve(Mesh::size_type(v.size() / 3), Mesh::size_type(f.size()), Mesh::size_type(f.size() / 3));
  for(std::size_t i = 0; i < v.size(); i += 3)
    mesh.add_vertex(fpsmooth::Point(v[i], v[i + 1], v[i + 2]));
  for(std::size_t t = 0; t < f.size() / 3; ++t)
  {
    const auto face = mesh.add_face(Mesh::Vertex_index(Mesh::size_type(f[3 * t])),
                                    Mesh::Vertex_index(Mesh::size_type(f[3 * t + 1])),
                                    Mesh::Vertex_index(Mesh::size_type(f[3 * t + 2])));
    if(face == Mesh::null_face())
      throw py::value_error("F row " + std::to_string(t) +
                            " cannot join the mesh: a non-manifold edge or vertex, a duplicate face, or an "
                            "orientation opposite to its neighbours'");
  }
  return mesh;
}

Mesh checked_mesh(const py::array& v, const py::array& f, const char* name = "V")
{
  const std::vector<double> vertices = checked_vertices(v, name);
  return mesh_of(vertices, checked_faces(f, vertices.size() / 3));
}

py::array_t<double> positions_of(const Mesh& mesh)
{
  py::array_t<double> result({py::ssize_t(mesh.number_of_vertices()), py::ssize_t(3)});
  auto out = result.mutable_unchecked<2>();
  for(auto v : mesh.vertices())
    for(int k = 0; k < 3; ++k)
      out(py::ssize_t(v.idx()), k) = mesh.point(v)[k];
  return result;
}

// A boolean mask of `count` entries, or (for faces only) an array of indices, as a mask.
std::vector<bool> mask_of(const py::array& a, std::size_t count, const char* name, bool indices_allowed)
{
  std::vector<bool> mask(count, false);
  if(a.dtype().kind() == 'b')
  {
    if(a.ndim() != 1 || std::size_t(a.shape(0)) != count)
      throw py::value_error(std::string(name) + " as a boolean mask must have " + std::to_string(count) + " entries");
    const auto values = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(a);
    for(std::size_t i = 0; i < count; ++i)
      mask[i] = values.data()[i];
    return mask;
  }
  if(!indices_allowed || (a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw py::type_error(std::string(name) + (indices_allowed ? " must be a boolean mask or an integer index array"
                                                              : " must be a boolean mask"));
  if(a.ndim() != 1)
    throw py::value_error(std::string(name) + " as indices must be one-dimensional");
  const auto values = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  for(py::ssize_t i = 0; i < values.size(); ++i)
  {
    const std::int64_t k = values.data()[i];
    if(k < 0 || std::uint64_t(k) >= count)
      throw py::value_error(std::string(name) + " has index " + std::to_string(k) + ", outside [0, " +
                            std::to_string(count) + ")");
    mask[std::size_t(k)] = true;
  }
  return mask;
}

template <typename T>
std::optional<T> checked_number(const std::optional<double>& value, const char* name, double lowest, double highest)
{
  if(!value)
    return std::nullopt;
  if(!(*value >= lowest && *value <= highest)) // NaN fails both
    throw py::value_error(std::string(name) + " must be between " + py::str(py::float_(lowest)).cast<std::string>() +
                          " and " + py::str(py::float_(highest)).cast<std::string>() + ", not " +
                          py::str(py::float_(*value)).cast<std::string>());
  return T(*value);
}

py::array_t<double> smooth(const py::array& v, const py::array& f, std::optional<double> iterations,
                           std::optional<std::string> filter, std::optional<double> sigma,
                           std::optional<double> normal_passes, std::optional<double> tangential,
                           std::optional<double> vertex_steps, std::optional<double> tolerance,
                           std::optional<py::array> constrained, std::optional<double> sharp_angle,
                           std::optional<py::array> faces, int threads, std::optional<double> spatial_sigma,
                           std::optional<double> range_sigma, std::optional<double> displacement_bound,
                           std::optional<double> rms_displacement_bound, std::optional<double> untangle,
                           std::optional<double> noise_corrections, std::optional<double> surface_reading,
                           std::optional<bool> count_untangling_in_bounds, std::optional<double> correlation_stop,
                           std::optional<double> curved_sigma_factor, std::optional<bool> low_pass,
                           std::optional<bool> rerun_at_iteration_limit,
                           std::optional<bool> rms_along_normals, std::optional<bool> near_mean,
                           std::optional<bool> tangential_along_features, std::optional<bool> bound_raise,
                           std::optional<bool> thin_sheets_out_of_correlation,
                           std::optional<bool> curvature_flow, std::optional<bool> thin_sheet_fairing,
                           std::optional<bool> high_noise_guidance, std::optional<bool> volume_restoration,
                           std::optional<double> vertex_area_exponent)
{
  Mesh mesh = checked_mesh(v, f);
  fpsmooth::Smoothing_request a;
  a.iterations = checked_number<unsigned int>(iterations, "iterations", 1, 1e6);
  if(iterations && *iterations != std::floor(*iterations))
    throw py::value_error("iterations must be a whole number");
  a.normal_passes = checked_number<unsigned int>(normal_passes, "normal_passes", 1, 1000);
  a.vertex_steps = checked_number<unsigned int>(vertex_steps, "vertex_steps", 1, 1000);
  a.sigma = checked_number<double>(sigma, "sigma", 1e-300, 1e300);
  a.spatial_sigma = checked_number<double>(spatial_sigma, "spatial_sigma", 1e-300, 1e300);
  a.range_sigma = checked_number<double>(range_sigma, "range_sigma", 1e-300, 1e300);
  a.tangential = checked_number<double>(tangential, "tangential", 0, 1);
  a.fold_untangling = checked_number<double>(untangle, "untangle", 0, 1);
  a.vertex_area_exponent = checked_number<double>(vertex_area_exponent, "vertex_area_exponent", 0, 1);
  a.noise_corrections = checked_number<unsigned int>(noise_corrections, "noise_corrections", 0, 10);
  if(noise_corrections && *noise_corrections != std::floor(*noise_corrections))
    throw py::value_error("noise_corrections must be a whole number");
  a.clean_surface_reading = checked_number<double>(surface_reading, "surface_reading", 0, 10);
  if(correlation_stop && !((*correlation_stop >= -1 && *correlation_stop <= 1) ||
                           *correlation_stop == std::numeric_limits<double>::infinity()))
    throw py::value_error("correlation_stop must be between -1 and 1 (inf: none)");
  a.correlation_stop = correlation_stop;
  a.curved_surface_sigma_factor = checked_number<double>(curved_sigma_factor, "curved_sigma_factor", 1, 100);
  a.tolerance = checked_number<double>(tolerance, "tolerance", 0, 1e300);
  a.sharp_angle = checked_number<double>(sharp_angle, "sharp_angle", 0, 180);
  if(displacement_bound && !(*displacement_bound >= 0)) // infinity allowed: unbounded
    throw py::value_error("displacement_bound must be non-negative (inf: unbounded)");
  a.displacement_bound = displacement_bound;
  if(rms_displacement_bound && !(*rms_displacement_bound >= 0))
    throw py::value_error("rms_displacement_bound must be non-negative (inf: unbounded)");
  a.rms_displacement_bound = rms_displacement_bound;
  a.count_untangling_in_bounds = count_untangling_in_bounds;
  a.curved_surface_low_pass = low_pass;
  a.curved_surface_rerun_at_iteration_limit = rerun_at_iteration_limit;
  a.rms_bound_along_normals = rms_along_normals;
  a.near_mean = near_mean;
  a.tangential_along_features = tangential_along_features;
  a.white_residual_bound_raise = bound_raise;
  a.correlation_leaves_out_thin_sheets = thin_sheets_out_of_correlation;
  a.curvature_flow_fallback = curvature_flow;
  a.thin_sheet_fairing = thin_sheet_fairing;
  a.high_noise_guidance = high_noise_guidance;
  a.volume_restoration = volume_restoration;
  if(filter)
  {
    const auto named = fpsmooth::filter_names().find(*filter);
    if(named == fpsmooth::filter_names().end())
      throw py::value_error("filter must be one of feature, mean, median, nearest, bilateral, guided, not '" + *filter + "'");
    a.filter = named->second;
  }
  if(constrained)
    a.constrained_vertices = mask_of(*constrained, mesh.number_of_vertices(), "constrained", false);
  if(faces)
    a.faces = mask_of(*faces, mesh.number_of_faces(), "faces", true);
  if(threads < 0)
    throw py::value_error("threads must be 0 (all cores) or positive");
  a.threads = threads;
  {
    py::gil_scoped_release release;
    fpsmooth::smooth(mesh, a);
  }
  return positions_of(mesh);
}

py::array_t<double> feature_measure(const py::array& v, const py::array& f)
{
  const Mesh mesh = checked_mesh(v, f);
  std::vector<double> values;
  {
    py::gil_scoped_release release;
    values = fpsmooth::measure_features(mesh).values;
  }
  py::array_t<double> result(py::ssize_t(values.size()));
  std::copy(values.begin(), values.end(), result.mutable_data());
  return result;
}

py::array_t<double> add_noise(const py::array& v, const py::array& f, double level, std::uint64_t seed,
                              const std::string& direction)
{
  Mesh mesh = checked_mesh(v, f);
  if(!(level >= 0 && level <= 100))
    throw py::value_error("level must be between 0 and 100 mean edge lengths");
  if(direction != "normal" && direction != "random")
    throw py::value_error("direction must be 'normal' or 'random', not '" + direction + "'");
  fpsmooth::add_gaussian_noise(mesh, level, fpsmooth::mean_edge_length(mesh), seed,
                               direction == "random" ? fpsmooth::Noise_direction::RANDOM
                                                     : fpsmooth::Noise_direction::NORMAL);
  return positions_of(mesh);
}

py::dict compare(const py::array& v_reference, const py::array& v, const py::array& f)
{
  const Mesh reference = checked_mesh(v_reference, f, "V_ref");
  const Mesh result = checked_mesh(v, f);
  if(reference.number_of_vertices() != result.number_of_vertices())
    throw py::value_error("V_ref and V must have the same number of rows");
  fpsmooth::Comparison c;
  {
    py::gil_scoped_release release;
    c = fpsmooth::compare_meshes(reference, result);
  }
  py::dict d;
  d["mean_normal_angle_degrees"] = c.mean_normal_angle_degrees;
  d["faces_compared"] = c.faces_compared;
  d["faces_flipped"] = c.faces_flipped;
  d["ev"] = c.ev;
  d["ev_per_mean_edge"] = c.ev_per_edge;
  d["ev_per_diagonal"] = c.ev_per_diagonal;
  d["hausdorff_per_diagonal"] = c.hausdorff_per_diagonal;
  d["volume_change"] = c.volume_change ? py::object(py::float_(*c.volume_change)) : py::object(py::none());
  return d;
}

} // namespace

PYBIND11_MODULE(_fpsmooth, m)
{
  m.doc() = "Feature-preserving smoothing (denoising) of triangle meshes given as numpy arrays.";
  m.def("smooth", &smooth, py::arg("V"), py::arg("F"), py::kw_only(), py::arg("iterations") = py::none(),
        py::arg("filter") = py::none(), py::arg("sigma") = py::none(), py::arg("normal_passes") = py::none(),
        py::arg("tangential") = py::none(), py::arg("vertex_steps") = py::none(),
        py::arg("tolerance") = py::none(), py::arg("constrained") = py::none(),
        py::arg("sharp_angle") = py::none(), py::arg("faces") = py::none(), py::arg("threads") = 1,
        py::arg("spatial_sigma") = py::none(), py::arg("range_sigma") = py::none(),
        py::arg("displacement_bound") = py::none(), py::arg("rms_displacement_bound") = py::none(),
        py::arg("untangle") = py::none(), py::arg("noise_corrections") = py::none(),
        py::arg("surface_reading") = py::none(), py::arg("count_untangling_in_bounds") = py::none(),
        py::arg("correlation_stop") = py::none(), py::arg("curved_sigma_factor") = py::none(),
        py::arg("low_pass") = py::none(), py::arg("rerun_at_iteration_limit") = py::none(),
        py::arg("rms_along_normals") = py::none(),
        py::arg("near_mean") = py::none(), py::arg("tangential_along_features") = py::none(),
        py::arg("bound_raise") = py::none(), py::arg("thin_sheets_out_of_correlation") = py::none(),
        py::arg("curvature_flow") = py::none(), py::arg("thin_sheet_fairing") = py::none(),
        py::arg("high_noise_guidance") = py::none(), py::arg("volume_restoration") = py::none(),
        py::arg("vertex_area_exponent") = py::none());
  m.def("feature_measure", &feature_measure, py::arg("V"), py::arg("F"));
  m.def("add_noise", &add_noise, py::arg("V"), py::arg("F"), py::arg("level"), py::arg("seed") = 1,
        py::arg("direction") = "normal");
  m.def("compare", &compare, py::arg("V_ref"), py::arg("V"), py::arg("F"));
}
