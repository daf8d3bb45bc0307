// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_MESH_IO_H
#define FPSMOOTH_MESH_IO_H

#include "mesh_types.h"
#include "obj_file.h"
#include "off_file.h"
#include "ply_file.h"
#include "stl_file.h"
#include "working_copy.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fpsmooth {

struct Read_options
{
  // told, one sentence each, what had to be repaired or triangulated on the working copy
  std::function<void(const std::string&)> report_repair;
};

// A mesh file as read: its vertices and faces as written and, for a PLY or OBJ file,
// everything else it holds (every element and property, its comments and its encoding;
// every line of an OBJ).
struct Mesh_file
{
  std::vector<Point> points;
  Polygons polygons;
  std::optional<Ply_file> ply;
  std::optional<Obj_file> obj;
  std::optional<Stl_file> stl;
  std::optional<Off_file> off;
};

// The extension of `path`, dot included, in lower case ("" if none).
std::string lower_extension(const std::string& path);

// Whether `path` ends in an extension the tool reads and writes (off, obj, ply, stl).
bool has_mesh_extension(const std::string& path);

// Reads an OFF, OBJ, PLY or STL file: PLY and OBJ with our own readers (everything
// kept), the others with CGAL's. Throws `File_error` naming the reason when the file is missing,
// unreadable, empty, malformed, has non-finite coordinates, out-of-range indices or no
// faces.
Mesh_file read_mesh_file(const std::string& path);

// Reads a file and makes its working copy (make_working_copy()): the triangle mesh the
// smoother works on.
Mesh read_triangle_mesh(const std::string& path, const Read_options& options = {});

// The encoding of a PLY or STL output: the input's (binary for an input of another
// format), or the one asked for.
enum class Output_encoding { same, ascii, binary };

struct Write_options
{
  // write the working copy's triangles instead of the file's faces
  bool triangles = false;
  Output_encoding encoding = Output_encoding::same;
  // told what the output's format cannot hold of the input
  std::function<void(const std::string&)> report_loss;
};

// Whether write_mesh_file_atomically() of `file` and `copy` to `path` reads the file's
// faces (`file.polygons`): not for a PLY written as PLY without vertex normals from a
// copy that did not triangulate, which keeps the PLY's own face element. The tool frees
// them before smoothing when it does not.
bool writer_reads_file_faces(const Mesh_file& file, const Working_copy& copy, const std::string& path);

// Writes `file` with the positions (and, where the file has them, vertex normals) of the
// smoothed working copy `copy`, to `path` atomically (write_file_atomically()). A PLY
// input written as PLY keeps every element, property, comment and its encoding, an OBJ
// written as OBJ every line but the numbers of its `v` and `vn` lines; any other output
// keeps the file's vertices in order and its faces as written.
void write_mesh_file_atomically(const Mesh_file& file, const Working_copy& copy, const std::string& path,
                                const Write_options& options = {});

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
