// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_MESH_IO_H
#define FPSMOOTH_MESH_IO_H

#include "mesh_types.h"

#include <functional>
#include <string>

namespace fpsmooth {

struct Read_options
{
  // polygons with more than three sides are split into triangles instead of refused
  bool triangulate = false;
  // told, one sentence each, what had to be repaired to make the file a mesh
  std::function<void(const std::string&)> report_repair;
};

// The extension of `path`, dot included, in lower case ("" if none).
std::string lower_extension(const std::string& path);

// Whether `path` ends in an extension the tool reads and writes (off, obj, ply, stl).
bool has_mesh_extension(const std::string& path);

// Reads a triangle mesh from an OFF, OBJ, PLY or STL file with CGAL's readers. A file
// that is a clean oriented manifold mesh is taken as it is, with all its vertices
// (coincident and unreferenced ones included). Only when it is not (non-manifold edges or
// vertices, inconsistent orientation, duplicate or degenerate faces) is it repaired with
// CGAL's polygon-soup repair and orientation, and `report_repair` told what changed.
// Throws `File_error` naming the reason when the file is missing, unreadable, empty,
// malformed, has non-finite coordinates or out-of-range indices, has polygons (unless
// `triangulate`), or cannot be repaired into a mesh.
Mesh read_triangle_mesh(const std::string& path, const Read_options& options = {});

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary output being written before the
// process dies, and turns "file too large" into a write error instead of a kill.
void install_interrupt_cleanup();

// Writes `mesh` in the format of `path`'s extension at full precision. The mesh is
// written to a temporary file in the same folder and renamed onto `path` only once it
// is complete; on failure nothing is left behind and an existing `path` is untouched.
void write_mesh_atomically(const Mesh& mesh, const std::string& path);

// Writes a file of any kind the same way: `write` fills the temporary it is given and
// says whether that succeeded; the temporary is then renamed onto `path`.
void write_file_atomically(const std::string& path, const std::function<bool(const std::string&)>& write);

// Checks that `path` can be written as an output before any work is done: a known mesh
// extension and an existing, writable folder.
void check_output_path(const std::string& path);

// Checks that `path` can be written: an existing, writable folder, and not a folder.
void check_output_folder(const std::string& path);

} // namespace fpsmooth

#endif
