// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "metrics.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1060000000 // CGAL 6 renamed the traits and deprecated the old header
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/median.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace fpsmooth {
namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
#if CGAL_VERSION_NR >= 1060000000
using Tree = CGAL::AABB_tree<CGAL::AABB_traits_3<Kernel, Primitive>>;
#else
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
#endif

std::vector<double> edge_lengths(const Mesh& mesh)
{
  std::vector<double> lengths;
  for(auto e : mesh.edges())
    lengths.push_back(std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh)))));
  return lengths;
}

// The unit normal of face f, or nothing for a degenerate face.
std::optional<Vector> unit_face_normal(const Mesh& mesh, Mesh::Face_index f)
{
  const auto h = mesh.halfedge(f);
  const Point& a = mesh.point(mesh.source(h));
  const Point& b = mesh.point(mesh.target(h));
  const Point& c = mesh.point(mesh.target(mesh.next(h)));
  const Vector n = CGAL::cross_product(b - a, c - a);
  const double l = std::sqrt(n.squared_length());
  if(!(l > 0))
    return std::nullopt;
  return n / l;
}

// The mean angle between matching face normals, in degrees; `compared` receives the
// number of faces where both normals exist, `flipped` those more than 90 degrees apart
// (folded over).
double mean_normal_angle(const Mesh& reference, const Mesh& result, std::size_t& compared, std::size_t& flipped)
{
  double sum = 0;
  compared = 0;
  flipped = 0;
  auto fr = result.faces().begin();
  for(auto f : reference.faces())
  {
    const auto n0 = unit_face_normal(reference, f);
    const auto n1 = unit_face_normal(result, *fr++);
    if(!n0 || !n1)
      continue;
    // atan2 of the sine and cosine: exact 0 for equal normals, where acos of a rounded
    // dot product reads 1e-7 degrees, and accurate for small angles
    const double c = (*n0) * (*n1);
    const double s = std::sqrt(CGAL::cross_product(*n0, *n1).squared_length());
    sum += std::atan2(s, c) * 180.0 / CGAL_PI;
    ++compared;
    flipped += c < 0 ? 1 : 0;
  }
  return compared == 0 ? 0.0 : sum / double(compared);
}

// sqrt of the vertex-area-weighted mean of squared distances from the vertices of
// `mesh` to `tree`'s surface (Ev of Sun et al. 2007); the vertex area is a third of
// the areas of its faces.
double area_weighted_rms_distance(const Mesh& mesh, const Tree& tree)
{
  std::vector<double> vertex_area(mesh.num_vertices(), 0.0);
  for(auto f : mesh.faces())
  {
    const double a = PMP::face_area(f, mesh) / 3.0;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      vertex_area[v] += a;
  }
  double sum = 0, total = 0;
  for(auto v : mesh.vertices())
  {
    sum += vertex_area[v] * tree.squared_distance(mesh.point(v));
    total += vertex_area[v];
  }
  return total > 0 ? std::sqrt(sum / total) : 0.0;
}

// The largest distance from the vertices and face centroids of `mesh` to `tree`; a
// vertex no face uses is not on the surface and is left out.
double one_sided_hausdorff(const Mesh& mesh, const Tree& tree)
{
  double largest = 0;
  for(auto v : mesh.vertices())
    if(!mesh.is_isolated(v))
      largest = std::max(largest, tree.squared_distance(mesh.point(v)));
  for(auto f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    const Point c = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                   mesh.point(mesh.target(mesh.next(h))));
    largest = std::max(largest, tree.squared_distance(c));
  }
  return std::sqrt(largest);
}

std::string number(double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

} // namespace

double mean_edge_length(const Mesh& mesh)
{
  const std::vector<double> lengths = edge_lengths(mesh);
  if(lengths.empty())
    return 0;
  double sum = 0;
  for(double l : lengths)
    sum += l;
  return sum / double(lengths.size());
}

double median_edge_length(const Mesh& mesh)
{
  std::vector<double> lengths = edge_lengths(mesh);
  return lengths.empty() ? 0.0 : CGAL::Polygon_mesh_processing::internal::Feature_preserving_smoothing::lower_median(lengths);
}

double bounding_box_diagonal(const Mesh& mesh)
{
  if(mesh.is_empty())
    return 0;
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Comparison compare_meshes(const Mesh& reference, const Mesh& result)
{
  if(reference.num_faces() != result.num_faces())
    throw std::invalid_argument("the meshes have " + std::to_string(reference.num_faces()) + " and " +
                                std::to_string(result.num_faces()) + " faces: faces are matched by index");
  Comparison c;
  c.mean_normal_angle_degrees = mean_normal_angle(reference, result, c.faces_compared, c.faces_flipped);

  Tree reference_tree(faces(reference).first, faces(reference).second, reference);
  Tree result_tree(faces(result).first, faces(result).second, result);
  reference_tree.accelerate_distance_queries();
  result_tree.accelerate_distance_queries();

  const double edge = mean_edge_length(reference);
  const double diagonal = bounding_box_diagonal(reference);
  c.ev = area_weighted_rms_distance(result, reference_tree);
  c.ev_per_edge = edge > 0 ? c.ev / edge : 0;
  c.ev_per_diagonal = diagonal > 0 ? c.ev / diagonal : 0;
  const double hausdorff = std::max(one_sided_hausdorff(result, reference_tree),
                                    one_sided_hausdorff(reference, result_tree));
  c.hausdorff_per_diagonal = diagonal > 0 ? hausdorff / diagonal : 0;

  if(CGAL::is_closed(reference) && CGAL::is_closed(result))
  {
    const double v0 = PMP::volume(reference);
    if(v0 != 0)
      c.volume_change = (PMP::volume(result) - v0) / v0;
  }
  return c;
}

std::string to_json(const Comparison& c)
{
  std::ostringstream os;
  os << "{\"mean_normal_angle_degrees\": " << number(c.mean_normal_angle_degrees)
     << ", \"faces_compared\": " << c.faces_compared << ", \"faces_flipped\": " << c.faces_flipped
     << ", \"ev\": " << number(c.ev)
     << ", \"ev_per_mean_edge\": " << number(c.ev_per_edge)
     << ", \"ev_per_diagonal\": " << number(c.ev_per_diagonal)
     << ", \"hausdorff_per_diagonal\": " << number(c.hausdorff_per_diagonal)
     << ", \"volume_change\": " << (c.volume_change ? number(*c.volume_change) : std::string("null")) << "}";
  return os.str();
}

std::string to_text(const Comparison& c)
{
  std::ostringstream os;
  os << "mean face-normal angle error (degrees): " << number(c.mean_normal_angle_degrees) << " over "
     << c.faces_compared << " faces\n"
     << "faces folded over (more than 90 degrees off): " << c.faces_flipped << "\n"
     << "Ev / mean edge length:                 " << number(c.ev_per_edge) << "\n"
     << "Ev / bounding-box diagonal:            " << number(c.ev_per_diagonal) << "\n"
     << "Hausdorff / bounding-box diagonal:     " << number(c.hausdorff_per_diagonal) << "\n"
     << "relative volume change:                "
     << (c.volume_change ? number(*c.volume_change) : std::string("n/a (open mesh)")) << "\n";
  return os.str();
}

} // namespace fpsmooth
