// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An ASCII OFF file held line by line (OFF and its COFF, NOFF, STOFF and 4OFF kinds, in
// any combination), so that a writer can give back every line as it was with only the
// coordinates and normals of the vertex lines changed: colours, texture coordinates,
// face colours and comments come back as written.
#ifndef FPSMOOTH_OFF_FILE_H
#define FPSMOOTH_OFF_FILE_H

#include "text_lines.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fpsmooth {

struct Off_file
{
  std::vector<std::string> lines;       // every line as written, without its '\n'
  bool normals = false;                 // N: three normal components after the coordinates
  bool homogeneous = false;             // 4: a fourth coordinate w, the point being (x, y, z) / w
  std::vector<std::size_t> vertex_line; // vertex -> its line
  std::vector<std::array<double, 3>> positions;
  std::vector<double> weights;          // 4OFF: each vertex's w, else empty
  std::size_t count_line = 0;           // the line of the vertex, face and edge counts
  std::vector<std::size_t> face_line;   // face -> its line
  std::vector<std::vector<std::size_t>> faces;
};

// Reads the ASCII OFF file `path`. Throws `File_error` naming the reason: an unknown
// header keyword (nOFF, with its dimension, is not read), counts that are not numbers or
// more than the file can hold, a vertex line with fewer numbers than its kind needs, a
// face line with fewer indices than it promises or an index out of range, or fewer
// vertex or face lines than the counts.
Off_file read_off_file(const std::string& path);

// Writes `file` to `path` with the vertex positions `positions` and, for NOFF, the unit
// normals `normals`; a face listed in `face_replacements` gets its lines instead of its
// own, and the face count follows. False on a write error.
bool write_off_file(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Face_lines>& face_replacements,
                    const std::string& path);

// The text after the indices on the line of face `f` (its colour), as written.
std::string off_face_attributes(const Off_file& file, std::size_t f);

} // namespace fpsmooth

#endif
