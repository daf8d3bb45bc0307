// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_MESH_IO_H
#define FPSMOOTH_MESH_IO_H

#include "mesh_types.h"

#include <string>

namespace fpsmooth {

// Whether `path` ends in an extension the tool reads and writes (off, obj, ply, stl).
bool has_mesh_extension(const std::string& path);

// Reads a triangle mesh from an OFF, OBJ, PLY or STL file with CGAL's readers. Throws
// `File_error` naming the reason when the file is missing, unreadable, empty, malformed,
// has non-finite coordinates, out-of-range indices, non-triangle faces or is not an
// oriented manifold surface.
Mesh read_triangle_mesh(const std::string& path);

// Writes `mesh` in the format of `path`'s extension at full precision. The mesh is
// written to a temporary file in the same folder and renamed onto `path` only once it
// is complete; on failure nothing is left behind and an existing `path` is untouched.
void write_mesh_atomically(const Mesh& mesh, const std::string& path);

// Checks that `path` can be written as an output before any work is done: a known
// extension and an existing, writable folder.
void check_output_path(const std::string& path);

} // namespace fpsmooth

#endif
