// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An STL file held whole: its encoding, its binary header and per-facet attribute bytes
// or its ASCII solids' names, and its facets' corners, welded into shared vertices so that
// the smoother sees a surface; a writer puts every facet back with its corners moved.
#ifndef FPSMOOTH_STL_FILE_H
#define FPSMOOTH_STL_FILE_H

#include "face_list.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fpsmooth {

struct Stl_file
{
  bool binary = false;
  std::string header;                      // binary: the 80 header bytes
  std::vector<std::uint16_t> attributes;   // binary: each facet's attribute bytes
  std::vector<std::string> solid_lines;    // ASCII: each "solid NAME" line as written
  std::vector<std::size_t> solid_first;    // ASCII: each solid's first facet
  std::vector<std::array<double, 3>> points;   // the distinct corners, in the order first met
  std::vector<std::array<std::size_t, 3>> facets; // each facet's corners among `points`
};

// Reads the STL file `path`, binary (80 bytes, a count, 50 bytes per facet: the file's
// size must be exactly that) or ASCII (solid, facet normal, outer loop, three vertex
// lines, endloop, endfacet, endsolid). Throws `File_error` naming the reason.
Stl_file read_stl_file(const std::string& path);

// Writes `file` to `path` in its own encoding with the vertex positions `positions` and
// each facet's normal recomputed from them; false on a write error.
bool write_stl_file(const Stl_file& file, const std::vector<std::array<double, 3>>& positions, const std::string& path);

// Makes `file` binary or ASCII; what the other encoding lacks is filled in (an 80-byte
// header naming fpsmooth and zero attribute bytes, or one solid named fpsmooth).
void set_stl_encoding(Stl_file& file, bool binary);

// An ASCII STL file of `faces` (triangles) on `positions`, as the tool writes a mesh
// that was not read from an STL file.
Stl_file make_stl_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces);

} // namespace fpsmooth

#endif
