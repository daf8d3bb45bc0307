// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An ASCII OFF file held line by line (OFF and its COFF, NOFF, STOFF and 4OFF kinds, in
// any combination), so that a writer can give back every line as it was with only the
// coordinates and normals of the vertex lines changed: colours, texture coordinates,
// face colours and comments come back as written.
#ifndef FPSMOOTH_OFF_FILE_H
#define FPSMOOTH_OFF_FILE_H

#include "face_list.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fpsmooth {

// The header's prefixes and what a binary body holds.
struct Off_file
{
  bool normals = false;      // N: three normal components after the coordinates
  bool homogeneous = false;  // 4: a fourth coordinate w, the point being (x, y, z) / w
  bool colors = false;       // C: a colour after the coordinates (and the normal)
  bool textures = false;     // ST: texture coordinates last
  std::vector<std::array<double, 3>> positions;
  std::vector<double> weights; // 4OFF: each vertex's w, else empty
  Face_list faces;

  // ASCII: every line as written, and where the counts, vertices and faces are
  std::vector<std::string> lines;
  std::size_t count_line = 0;
  std::vector<std::size_t> vertex_line, face_line;

  // binary ("OFF BINARY"): the header's bytes, the edge count, each vertex's floats,
  // and each face's record (count, indices, colour count, colour) as written
  bool binary = false;
  std::string binary_header;
  std::int32_t edges = 0;
  std::size_t vertex_floats = 0;
  std::vector<float> vertex_values;
  std::string face_bytes;
  std::vector<std::size_t> face_offsets; // faces + 1 offsets into face_bytes
};

// Reads the OFF file `path`, ASCII or binary. Throws `File_error` naming the reason: an
// unknown header keyword (nOFF, with its dimension, is not read), counts that are not
// numbers or more than the file can hold, a vertex with fewer numbers than its kind
// needs, a face with fewer indices than it promises or an index out of range, or fewer
// vertices or faces than the counts.
Off_file read_off_file(const std::string& path);

// An ASCII OFF file of `positions` and `faces` only, as the tool writes a mesh that was
// not read from an OFF file.
Off_file make_off_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces);

// The triangles that take the place of face `face` in an output, each with its colour.
struct Off_face_triangles
{
  std::size_t face;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// Writes `file` to `path` in its encoding with the vertex positions `positions` and, for
// NOFF, the unit normals `normals`; a face listed in `splits` becomes its triangles, and
// the face count follows. False on a write error.
bool write_off_file(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Off_face_triangles>& splits,
                    const std::string& path);

} // namespace fpsmooth

#endif
