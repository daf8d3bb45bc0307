// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "working_copy.h"
#include "soup_check.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace fpsmooth {

namespace {

using Soup = std::vector<std::vector<std::size_t>>;

// "3 points welded, ": `n` with the singular or plural noun, or nothing when n = 0.
std::string count_of(std::size_t n, const std::string& one, const std::string& many, const std::string& verb)
{
  return n == 0 ? std::string() : std::to_string(n) + " " + (n == 1 ? one : many) + " " + verb + ", ";
}

// The first point of each run of coincident points, for every point.
std::vector<std::size_t> weld_coincident_points(const std::vector<Point>& points)
{
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<std::size_t> welded(points.size());
  for(std::size_t k = 0; k < order.size(); ++k)
    welded[order[k]] = (k > 0 && points[order[k]] == points[order[k - 1]]) ? welded[order[k - 1]] : order[k];
  return welded;
}

// Records the copies orient_polygon_soup makes of non-manifold vertices.
struct Split_recorder : public PMP::Default_orientation_visitor
{
  std::vector<std::size_t>* file_vertex;
  void duplicated_vertex(std::size_t original, std::size_t copy)
  {
    file_vertex->resize(std::max(file_vertex->size(), copy + 1));
    (*file_vertex)[copy] = (*file_vertex)[original];
  }
};

// The faces of `polygons` through `representative`, those with a repeated vertex left
// out; `face` gets the file face of each face kept.
Soup faces_with_distinct_vertices(const Polygons& polygons, const std::vector<std::size_t>& representative,
                                  std::vector<std::size_t>& face)
{
  Soup kept;
  face.clear();
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    std::vector<std::size_t> polygon;
    for(std::size_t v : polygons[f])
      polygon.push_back(representative[v]);
    std::vector<std::size_t> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    if(polygon.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      continue;
    kept.push_back(std::move(polygon));
    face.push_back(f);
  }
  return kept;
}

// `polygons` without the faces that use the same vertices as an earlier one, whatever
// their order; `face` follows.
Soup faces_without_duplicates(Soup polygons, std::vector<std::size_t>& face)
{
  std::vector<std::vector<std::size_t>> sorted(polygons);
  for(auto& s : sorted)
    std::sort(s.begin(), s.end());
  std::vector<std::size_t> order(polygons.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sorted[a] < sorted[b]; });
  std::vector<bool> duplicate(polygons.size(), false);
  for(std::size_t k = 1; k < order.size(); ++k)
    duplicate[order[k]] = sorted[order[k]] == sorted[order[k - 1]];
  Soup kept;
  std::vector<std::size_t> kept_face;
  for(std::size_t k = 0; k < polygons.size(); ++k)
    if(!duplicate[k])
    {
      kept.push_back(std::move(polygons[k]));
      kept_face.push_back(face[k]);
    }
  face = std::move(kept_face);
  return kept;
}

// Welds, leaves out faces with a repeated vertex and duplicate faces, orients and
// splits non-manifold vertices, on a copy of `points`; returns the copy's polygons.
Soup repair(const std::string& path, std::vector<Point>& points, const Polygons& file_polygons, Working_copy& copy,
            const std::function<void(const std::string&)>& report_repair)
{
  copy.representative = weld_coincident_points(points);
  std::size_t welded = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
    welded += copy.representative[v] != v;
  const std::size_t faces_before = file_polygons.size();
  Soup polygons = faces_with_distinct_vertices(file_polygons, copy.representative, copy.file_face);
  const std::size_t degenerate = faces_before - polygons.size();
  polygons = faces_without_duplicates(std::move(polygons), copy.file_face);
  const std::size_t duplicates = faces_before - degenerate - polygons.size();
  if(polygons.empty())
    throw File_error(path, "contains no face with three distinct vertices");
  const std::size_t points_before = points.size();
  Split_recorder recorder;
  recorder.file_vertex = &copy.file_vertex;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(recorder));
  if(!is_polygon_soup_a_polygon_mesh(polygons, points.size()))
    throw File_error(path, "is not a manifold surface and could not be repaired into one");
  copy.repaired = true;
  if(!report_repair)
    return polygons;
  std::string what = "not a clean oriented manifold mesh, repaired on a working copy (the output keeps the file's "
                     "vertices and faces): ";
  what += count_of(welded, "coincident point", "coincident points", "welded");
  what += count_of(degenerate, "face with a repeated vertex", "faces with a repeated vertex", "left out");
  what += count_of(duplicates, "duplicate face", "duplicate faces", "left out");
  what += count_of(points.size() - points_before, "non-manifold vertex copy", "non-manifold vertex copies",
                   "made (they move together)");
  what += "faces oriented consistently";
  report_repair(what);
  return polygons;
}

// Whether face `f` is a simple polygon as CGAL's triangulate_faces sees it: projected
// along its compute_face_normal(), with the orientation predicate of
// Projection_traits_3 that the constrained triangulation uses (a non-planar pentagon
// simple when seen along a coordinate axis crosses itself along its normal, and the
// triangulation dereferences a null face: fuzz/corpus/obj_triangulate_skew_pentagon). Edges that touch, overlap or
// cross, and corners that fold back, make it not simple; so does a null normal.
bool is_simple_polygon(const Mesh& mesh, Mesh::Face_index f)
{
  const Vector normal = PMP::compute_face_normal(f, mesh);
  if(normal == CGAL::NULL_VECTOR)
    return false;
  const auto orientation = CGAL::Projection_traits_3<Kernel>(normal).orientation_2_object();
  const auto in_plane = [&](const Vector& w) { return w - ((w * normal) / (normal * normal)) * normal; };
  // p, collinear with the segment ab in the projection, lies on it
  const auto on_segment = [&](const Point& a, const Point& b, const Point& p) {
    const double t = in_plane(p - a) * in_plane(b - a);
    return t >= 0 && t <= in_plane(b - a).squared_length();
  };
  const auto segments_meet = [&](const Point& a, const Point& b, const Point& d, const Point& e) {
    const CGAL::Orientation o[4] = {orientation(a, b, d), orientation(a, b, e), orientation(d, e, a),
                                    orientation(d, e, b)};
    if(o[0] != o[1] && o[2] != o[3] && std::find(std::begin(o), std::end(o), CGAL::COLLINEAR) == std::end(o))
      return true;
    return (o[0] == CGAL::COLLINEAR && on_segment(a, b, d)) || (o[1] == CGAL::COLLINEAR && on_segment(a, b, e)) ||
           (o[2] == CGAL::COLLINEAR && on_segment(d, e, a)) || (o[3] == CGAL::COLLINEAR && on_segment(d, e, b));
  };
  std::vector<Point> q;
  for(auto h : halfedges_around_face(mesh.halfedge(f), mesh))
    q.push_back(mesh.point(mesh.target(h)));
  const std::size_t k = q.size();
  for(std::size_t i = 0; i < k; ++i)
  {
    const Point &a = q[i], &b = q[(i + 1) % k], &c = q[(i + 2) % k];
    if(orientation(a, b, c) == CGAL::COLLINEAR && !(in_plane(b - a) * in_plane(c - b) > 0))
      return false; // folds back, or repeats a point
    for(std::size_t j = i + 2; j < k; ++j)
      if((j + 1) % k != i && segments_meet(a, b, q[j], q[(j + 1) % k]))
        return false; // the edge before a, which shares a, is skipped
  }
  return true;
}

// Splits the polygons of the copy into triangles with CGAL's triangulate_face, after
// refusing what it does not survive: a polygon that is not simple in its own plane (no
// area, or edges crossing) breaks or throws in its projected triangulation
// (fuzz/corpus/obj_triangulate_crossing_polygon); two polygons sharing two edges can both
// get the same diagonal, which leaves an invalid halfedge structure
// (obj_triangulate_duplicate_diagonal). Each new triangle is of the face it splits.
void triangulate(const std::string& path, Working_copy& copy, const std::function<void(const std::string&)>& report)
{
  Mesh& mesh = copy.mesh;
  const std::size_t faces_before = mesh.num_faces();
  for(std::size_t f = 0; f < faces_before; ++f)
  {
    const Mesh::Face_index face(static_cast<Mesh::size_type>(f));
    if(mesh.degree(face) == 3)
      continue;
    if(!is_simple_polygon(mesh, face))
      throw File_error(path, "face " + std::to_string(copy.file_face[f]) +
                               " is not a simple polygon (no area, or crossing edges) and cannot be triangulated");
    bool triangulated = false;
    try
    {
      triangulated = PMP::triangulate_face(face, mesh);
    }
    catch(const std::exception&)
    {
    }
    if(!triangulated)
      throw File_error(path, "face " + std::to_string(copy.file_face[f]) + " could not be triangulated");
    copy.file_face.resize(mesh.num_faces(), copy.file_face[f]);
  }
  if(!CGAL::is_valid_polygon_mesh(mesh) || !CGAL::is_triangle_mesh(mesh))
    throw File_error(path, "has polygons that could not be triangulated into a valid mesh");
  copy.triangulated = true;
  if(report)
    report("smoothed on a triangulation of its polygons: " + std::to_string(faces_before) + " faces became " +
           std::to_string(mesh.num_faces()) + " triangles");
}

// The flat arrays of a clean triangle file: its points, its faces, nothing constrained.
Triangle_input triangle_input(const std::vector<Point>& points, const Polygons& polygons)
{
  namespace fps = CGAL::Polygon_mesh_processing::internal::Feature_preserving_smoothing;
  Triangle_input input;
  input.points.reserve(points.size());
  for(const Point& p : points)
    input.points.push_back(fps::to_vec3(p));
  input.triangles.reserve(polygons.size());
  for(const Face_span polygon : polygons)
    input.triangles.push_back({{fps::Index(polygon[0]), fps::Index(polygon[1]), fps::Index(polygon[2])}});
  return input;
}

bool all_triangles(const Polygons& polygons)
{
  return polygons.uniform_degree() == 3;
}

} // namespace

Working_copy make_working_copy(const std::string& path, const std::vector<Point>& points, const Polygons& polygons,
                               const std::function<void(const std::string&)>& report_repair, Working_form form)
{
  if(polygons.empty())
    throw File_error(path, "contains no faces");
  Working_copy copy;
  const bool clean = is_polygon_soup_a_polygon_mesh(polygons, points.size());
  if(clean && form == Working_form::triangles_if_clean && all_triangles(polygons) &&
     points.size() < std::size_t((std::numeric_limits<std::uint32_t>::max)()))
  {
    copy.triangles = triangle_input(points, polygons);
    return copy;
  }
  copy.file_vertex.resize(points.size());
  std::iota(copy.file_vertex.begin(), copy.file_vertex.end(), std::size_t(0));
  copy.representative = copy.file_vertex;
  copy.file_face.resize(polygons.size());
  std::iota(copy.file_face.begin(), copy.file_face.end(), std::size_t(0));
  if(clean)
    PMP::polygon_soup_to_polygon_mesh(points, polygons.to_vectors(), copy.mesh);
  else
  {
    std::vector<Point> working_points = points;
    const Soup working_polygons = repair(path, working_points, polygons, copy, report_repair);
    PMP::polygon_soup_to_polygon_mesh(working_points, working_polygons, copy.mesh);
  }
  if(!CGAL::is_triangle_mesh(copy.mesh))
    triangulate(path, copy, report_repair);
  return copy;
}

std::size_t number_of_triangles(const Working_copy& copy, const Polygons& polygons)
{
  return copy.triangles ? polygons.size() : std::size_t(copy.mesh.num_faces());
}

std::vector<std::array<double, 3>> file_positions(const Working_copy& copy, const std::vector<Point>& original)
{
  if(copy.triangles)
  {
    std::vector<std::array<double, 3>> positions(copy.triangles->points.size());
    for(std::size_t v = 0; v < positions.size(); ++v)
      positions[v] = {{copy.triangles->points[v].x, copy.triangles->points[v].y, copy.triangles->points[v].z}};
    return positions;
  }
  std::vector<std::array<double, 3>> sum(original.size(), {{0, 0, 0}});
  std::vector<std::size_t> copies(original.size(), 0);
  for(auto v : copy.mesh.vertices())
  {
    if(copy.mesh.is_isolated(v))
      continue;
    const std::size_t f = copy.file_vertex[std::size_t(v)];
    const Point& p = copy.mesh.point(v);
    for(int k = 0; k < 3; ++k)
      sum[f][k] += p[k];
    ++copies[f];
  }
  std::vector<std::array<double, 3>> positions(original.size());
  for(std::size_t v = 0; v < original.size(); ++v)
  {
    const std::size_t r = copy.representative[v];
    for(int k = 0; k < 3; ++k)
      positions[v][k] = copies[r] > 0 ? sum[r][k] / double(copies[r]) : original[v][k];
  }
  return positions;
}

std::vector<std::array<double, 3>> file_vertex_normals(const Working_copy& copy, const Polygons& polygons,
                                                       std::size_t number_of_file_vertices)
{
  std::vector<Vector> sum(number_of_file_vertices, CGAL::NULL_VECTOR);
  if(copy.triangles)
    for(const Face_span t : polygons)
    {
      // the corners in the order a mesh made from the file turns around the face from its halfedge
      const auto& p = copy.triangles->points;
      const Point a(p[t[2]].x, p[t[2]].y, p[t[2]].z), b(p[t[0]].x, p[t[0]].y, p[t[0]].z),
        c(p[t[1]].x, p[t[1]].y, p[t[1]].z);
      const Vector twice_area_normal = CGAL::cross_product(b - a, c - a);
      for(auto v : t)
        sum[v] += twice_area_normal;
    }
  for(auto f : copy.mesh.faces())
  {
    const auto h = copy.mesh.halfedge(f);
    const Point& a = copy.mesh.point(copy.mesh.source(h));
    const Point& b = copy.mesh.point(copy.mesh.target(h));
    const Point& c = copy.mesh.point(copy.mesh.target(copy.mesh.next(h)));
    const Vector twice_area_normal = CGAL::cross_product(b - a, c - a);
    for(auto v : vertices_around_face(h, copy.mesh))
      sum[copy.file_vertex[std::size_t(v)]] += twice_area_normal;
  }
  std::vector<std::array<double, 3>> normals(number_of_file_vertices, {{0, 0, 0}});
  for(std::size_t v = 0; v < number_of_file_vertices; ++v)
  {
    const Vector& n = sum[copy.triangles ? v : copy.representative[v]];
    const double length = std::sqrt(n.squared_length());
    if(length > 0)
      normals[v] = {{n.x() / length, n.y() / length, n.z() / length}};
  }
  return normals;
}

std::vector<bool> working_vertex_selection(const Working_copy& copy, const std::vector<bool>& selected)
{
  if(copy.triangles)
    return selected;
  std::vector<bool> representative_selected(selected.size(), false);
  for(std::size_t v = 0; v < selected.size(); ++v)
    if(selected[v])
      representative_selected[copy.representative[v]] = true;
  std::vector<bool> working(copy.file_vertex.size());
  for(std::size_t w = 0; w < working.size(); ++w)
    working[w] = representative_selected[copy.file_vertex[w]];
  return working;
}

std::vector<bool> working_face_selection(const Working_copy& copy, const std::vector<bool>& selected)
{
  if(copy.triangles)
    return selected;
  std::vector<bool> working(copy.file_face.size());
  for(std::size_t t = 0; t < working.size(); ++t)
    working[t] = selected[copy.file_face[t]];
  return working;
}

std::vector<std::array<std::size_t, 3>> triangle_corners(const Working_copy& copy, const Polygons& polygons)
{
  std::vector<std::array<std::size_t, 3>> corners;
  corners.reserve(copy.mesh.num_faces());
  for(auto f : copy.mesh.faces())
  {
    const Face_span polygon = polygons[copy.file_face[std::size_t(f)]];
    std::array<std::size_t, 3> triangle{{0, 0, 0}};
    int k = 0;
    for(auto v : vertices_around_face(copy.mesh.halfedge(f), copy.mesh))
    {
      const std::size_t stands_for = copy.file_vertex[std::size_t(v)];
      std::size_t corner = 0;
      while(corner + 1 < polygon.size() && copy.representative[polygon[corner]] != stands_for)
        ++corner;
      triangle[k++] = corner;
    }
    corners.push_back(triangle);
  }
  return corners;
}

} // namespace fpsmooth
