// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An OBJ file held line by line, so that a writer can give back every line as it was
// (texture coordinates, normals, faces with their v/vt/vn triples, objects, groups,
// smoothing groups, materials, comments) with only the numbers of the `v` lines changed.
#ifndef FPSMOOTH_OBJ_FILE_H
#define FPSMOOTH_OBJ_FILE_H

#include "face_list.h"
#include "text_lines.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fpsmooth {

// One corner of an OBJ face: its vertex, and its texture coordinate and normal or -1
// (all 0-based, relative indices resolved).
struct Obj_corner
{
  std::size_t vertex = 0;
  long long texture = -1, normal = -1;
};

struct Obj_file
{
  std::vector<std::string> lines;        // every line as written, without its '\n'
  std::vector<std::size_t> vertex_line;  // vertex -> its `v` line
  std::vector<std::array<double, 3>> positions;
  std::vector<std::size_t> normal_line;  // normal -> its `vn` line
  std::vector<std::size_t> face_line;    // face -> its `f` line
  std::vector<std::vector<Obj_corner>> faces;
};

// Reads the OBJ file `path`. Throws `File_error` naming the line when a `v` line has
// fewer than three numbers, a face has fewer than three corners, or an index is 0, not
// a number, relative to nothing read before it or names no vertex, texture coordinate or
// normal of the file; lines of other kinds are kept as they are.
Obj_file read_obj_file(const std::string& path);

// Writes `file` to `path` with the vertex positions `positions` and, for every normal
// some face corner uses, the unit normal `normals` gives it (others stay as written); a
// face listed in `face_replacements` gets its lines instead of its own. False on a write error.
bool write_obj_file(const Obj_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Face_lines>& face_replacements,
                    const std::string& path);

// An OBJ file of `positions` and `faces` only, as the tool writes a mesh that was not
// read from an OBJ file.
Obj_file make_obj_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces);

// The unit normal of every normal of `file` that face corners use: the area-weighted mean
// of the normals of the faces whose corners use it, at `positions`; others zero.
std::vector<std::array<double, 3>> obj_corner_normals(const Obj_file& file,
                                                      const std::vector<std::array<double, 3>>& positions);

// The corner tokens ("3/1/2") of face `f` as written on its line.
std::vector<std::string> obj_corner_tokens(const Obj_file& file, std::size_t f);

} // namespace fpsmooth

#endif
