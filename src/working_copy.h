// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The triangle mesh the smoother works on, made from a file's vertices and faces, and the
// way back: whatever repair or triangulation the computation needs happens on this copy,
// and the file keeps exactly its vertices, in order, and its faces as they were written.
#ifndef FPSMOOTH_WORKING_COPY_H
#define FPSMOOTH_WORKING_COPY_H

#include "face_list.h"
#include "mesh_types.h"

#include <CGAL/Polygon_mesh_processing/internal/Feature_preserving_smoothing/triangle_arrays.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fpsmooth {

using Polygons = Face_list;
using Triangle_input = CGAL::Polygon_mesh_processing::internal::Feature_preserving_smoothing::Triangle_input;

// What the copy of a clean triangle mesh is made of: a CGAL mesh, or the file's own
// vertices and triangles as flat arrays (what the smoothing works on; no halfedge
// structure is built).
enum class Working_form
{
  mesh,
  triangles_if_clean
};

struct Working_copy
{
  Mesh mesh;                              // a valid triangle mesh, empty when `triangles` holds the copy
  // a clean triangle file's vertices and faces, as they are (the smoothing releases the
  // faces: they are the file's)
  std::optional<Triangle_input> triangles;
  // the way back to the file from `mesh` (with `triangles` all three are empty: the
  // working vertices and faces are the file's, one for one)
  std::vector<std::size_t> file_vertex;   // working vertex -> the file vertex it stands for
  std::vector<std::size_t> representative;// file vertex -> the file vertex its copies stand for
  std::vector<std::size_t> file_face;     // working face -> the file face it is (part of)
  bool repaired = false, triangulated = false;
};

// Makes the working copy of a file's `points` and `polygons` (indices in range, points
// finite). A clean oriented manifold mesh is taken as it is, vertex for vertex. Otherwise
// coincident points are welded, faces with repeated vertices and duplicate faces are
// left out, faces are oriented consistently and non-manifold vertices split (CGAL's
// orient_polygon_soup), all on the copy; `report_repair` is told what changed. Polygons
// are split into triangles (CGAL's triangulate_face). Throws `File_error` (naming `path`)
// when no face is left, the soup cannot be made a manifold mesh, or a polygon is not
// simple enough to triangulate.
// With `Working_form::triangles_if_clean`, a clean oriented manifold triangle mesh
// becomes `triangles`, and nothing else: its vertices and faces are the file's.
Working_copy make_working_copy(const std::string& path, const std::vector<Point>& points, const Polygons& polygons,
                               const std::function<void(const std::string&)>& report_repair = {},
                               Working_form form = Working_form::mesh);

// The number of working triangles of the copy of a file with faces `polygons`.
std::size_t number_of_triangles(const Working_copy& copy, const Polygons& polygons);

// The position of every file vertex after smoothing the copy: the mean of the working
// vertices that stand for it (the split copies of a vertex move together); a vertex no
// face uses keeps its position `original` (not read when `copy.triangles` holds the
// file's points: a vertex the smoothing does not move keeps its own there).
std::vector<std::array<double, 3>> file_positions(const Working_copy& copy, const std::vector<Point>& original);

// The unit normal of every file vertex on the working mesh (the area-weighted mean of
// the normals of its faces, over all its copies); zero where it has none.
std::vector<std::array<double, 3>> file_vertex_normals(const Working_copy& copy, const Polygons& polygons,
                                                       std::size_t number_of_file_vertices);

// The working vertices that stand for a selected file vertex (`selected`, one per file
// vertex): a vertex welded with a selected one, or split from one, is selected too.
std::vector<bool> working_vertex_selection(const Working_copy& copy, const std::vector<bool>& selected);

// The working faces that are (part of) a selected file face (`selected`, one per file face).
std::vector<bool> working_face_selection(const Working_copy& copy, const std::vector<bool>& selected);

// For each working triangle, in working-face order, the positions in its file face
// (`polygons[copy.file_face[t]]`) of its three corners.
std::vector<std::array<std::size_t, 3>> triangle_corners(const Working_copy& copy, const Polygons& polygons);

} // namespace fpsmooth

#endif
