// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "feature_output.h"

#include "mesh_io.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/face_feature_measure.h>
#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace fpsmooth {

namespace {

double largest(const std::vector<double>& values)
{
  double m = 0;
  for(double v : values)
    m = std::max(m, v);
  return m;
}

// Blue (0) through cyan, green and yellow to red (1).
std::array<int, 3> ramp(double t)
{
  static const double stops[5][3] = {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int k = std::min(3, int(t));
  const double u = t - k;
  std::array<int, 3> rgb{};
  for(int c = 0; c < 3; ++c)
    rgb[c] = int(std::lround((1 - u) * stops[k][c] + u * stops[k + 1][c]));
  return rgb;
}

void write_vertices(std::ostream& os, const Mesh& mesh)
{
  for(auto v : mesh.vertices())
    os << mesh.point(v).x() << ' ' << mesh.point(v).y() << ' ' << mesh.point(v).z() << '\n';
}

std::array<std::size_t, 3> corners(const Mesh& mesh, Mesh::Face_index f)
{
  std::array<std::size_t, 3> c{};
  std::size_t k = 0;
  for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
    c[k++] = std::size_t(v);
  return c;
}

void write_ply(std::ostream& os, const Mesh& mesh, const std::vector<double>& values)
{
  os << "ply\nformat ascii 1.0\ncomment fpsmooth: face feature measure s (eqs. 7-8)\n"
     << "element vertex " << mesh.num_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
     << "element face " << mesh.num_faces() << "\nproperty list uchar int vertex_indices\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\nend_header\n";
  write_vertices(os, mesh);
  const double top = largest(values);
  for(auto f : mesh.faces())
  {
    const double s = values[std::size_t(f)];
    const auto c = corners(mesh, f);
    const auto rgb = ramp(top > 0 ? std::sqrt(s / top) : 0.0);
    os << "3 " << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << rgb[0] << ' ' << rgb[1] << ' ' << rgb[2] << ' '
       << float(s) << '\n';
  }
}

void write_vtk(std::ostream& os, const Mesh& mesh, const std::vector<double>& values)
{
  os << "# vtk DataFile Version 3.0\nfpsmooth: face feature measure s (eqs. 7-8)\nASCII\nDATASET POLYDATA\n"
     << "POINTS " << mesh.num_vertices() << " double\n";
  write_vertices(os, mesh);
  os << "POLYGONS " << mesh.num_faces() << ' ' << 4 * mesh.num_faces() << '\n';
  for(auto f : mesh.faces())
  {
    const auto c = corners(mesh, f);
    os << "3 " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  }
  os << "CELL_DATA " << mesh.num_faces() << "\nSCALARS feature_measure double 1\nLOOKUP_TABLE default\n";
  for(auto f : mesh.faces())
    os << values[std::size_t(f)] << '\n';
}

// Writes what `fill` puts into a stream to `path` through write_file_atomically.
template <typename Fill>
void write_text_atomically(const std::string& path, const Fill& fill)
{
  write_file_atomically(path, [&](const std::string& temporary) {
    std::ofstream os(temporary, std::ios::binary | std::ios::trunc);
    os << std::setprecision(17);
    fill(os);
    os.flush();
    return bool(os);
  });
}

} // namespace

Face_feature_measures measure_features(const Mesh& mesh)
{
  Mesh copy = mesh; // property maps are added to a copy: the caller's mesh stays as it is
  auto normals = copy.add_property_map<Mesh::Face_index, Vector>("f:fpsmooth_n", CGAL::NULL_VECTOR).first;
  auto measures = copy.add_property_map<Mesh::Face_index, double>("f:fpsmooth_s", 0.0).first;
  PMP::compute_face_normals(copy, normals);
  const auto neighborhoods = PMP::compute_face_neighborhoods(copy);
  PMP::compute_face_feature_measures(neighborhoods, normals, measures);
  Face_feature_measures result;
  result.automatic_sigma = PMP::automatic_feature_sigma(neighborhoods, measures, normals);
  for(auto f : copy.faces())
    result.values.push_back(measures[f]);
  return result;
}

void check_face_values_path(const std::string& path)
{
  const std::string ext = lower_extension(path);
  if(ext != ".ply" && ext != ".vtk")
    throw File_error(path, "unknown extension for face values '" + ext + "' (expected .ply or .vtk)");
  check_output_folder(path);
}

void write_face_values(const Mesh& mesh, const std::vector<double>& values, const std::string& path)
{
  check_face_values_path(path);
  if(lower_extension(path) == ".ply")
    write_text_atomically(path, [&](std::ostream& os) { write_ply(os, mesh, values); });
  else
    write_text_atomically(path, [&](std::ostream& os) { write_vtk(os, mesh, values); });
}

void write_histogram_svg(const std::vector<double>& values, double sigma, const std::string& path)
{
  if(lower_extension(path) != ".svg")
    throw File_error(path, "the histogram is an SVG image: give a .svg file");
  const int bins = 50;
  const double top = largest(values), scale = top > 0 ? 100.0 / top : 0.0;
  std::vector<std::size_t> count(bins, 0);
  for(double v : values)
    ++count[std::min(bins - 1, int(v * scale / 100.0 * bins))];
  const std::size_t highest = std::max<std::size_t>(1, *std::max_element(count.begin(), count.end()));
  const double left = 60, bottom = 260, width = 500, height = 220, bar = width / bins;
  write_text_atomically(path, [&](std::ostream& os) {
    os << std::setprecision(6) << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"310\" "
       << "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"600\" height=\"310\" fill=\"white\"/>\n";
    for(int b = 0; b < bins; ++b)
    {
      const double h = height * double(count[b]) / double(highest);
      os << "<rect x=\"" << left + b * bar << "\" y=\"" << bottom - h << "\" width=\"" << bar * 0.9
         << "\" height=\"" << h << "\" fill=\"#4a78b5\"/>\n";
    }
    os << "<line x1=\"" << left << "\" y1=\"" << bottom << "\" x2=\"" << left + width << "\" y2=\"" << bottom
       << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << bottom << "\" x2=\"" << left << "\" y2=\""
       << bottom - height << "\" stroke=\"black\"/>\n";
    for(int tick = 0; tick <= 100; tick += 20)
      os << "<text x=\"" << left + width * tick / 100.0 << "\" y=\"" << bottom + 16 << "\" text-anchor=\"middle\">"
         << tick << "</text>\n";
    os << "<text x=\"" << left - 6 << "\" y=\"" << bottom - height + 4 << "\" text-anchor=\"end\">" << highest
       << "</text>\n<text x=\"" << left - 6 << "\" y=\"" << bottom + 4 << "\" text-anchor=\"end\">0</text>\n"
       << "<text x=\"" << left + width / 2 << "\" y=\"" << bottom + 36 << "\" text-anchor=\"middle\">"
       << "feature measure s, normalised to 0..100 (" << values.size() << " faces)</text>\n";
    const double x = left + width * std::min(100.0, sigma * scale) / 100.0;
    os << "<line x1=\"" << x << "\" y1=\"" << bottom << "\" x2=\"" << x << "\" y2=\"" << bottom - height
       << "\" stroke=\"#c0392b\" stroke-width=\"2\" stroke-dasharray=\"6,3\"/>\n<text x=\"" << x + 4 << "\" y=\""
       << bottom - height + 14 << "\" fill=\"#c0392b\">automatic sigma = " << sigma * scale << "</text>\n</svg>\n";
  });
}

} // namespace fpsmooth
