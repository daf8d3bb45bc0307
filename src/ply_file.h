// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A PLY file held whole: its header, every element and every property, in order and
// with its type, so that a writer can put everything back around new vertex positions.
#ifndef FPSMOOTH_PLY_FILE_H
#define FPSMOOTH_PLY_FILE_H

#include "face_list.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fpsmooth {

// The scalar types of the PLY format (each also has its sized name: int8, float32, ...).
enum class Ply_type : unsigned char { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

// How a PLY body is stored.
enum class Ply_encoding { ascii, binary_little_endian, binary_big_endian };

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::float32;   // of the value, or of the items of a list
  bool is_list = false;
  Ply_type count_type = Ply_type::uint8; // of a list's count
};

// One element of the header and the values of all its items, packed as a binary PLY in
// the machine's byte order would hold them (a list as its count, then its items).
struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
  std::vector<unsigned char> data;
  // bytes per item when all items have one size and their lists one length each (always
  // without lists; the faces of a triangle mesh), else 0
  std::size_t stride = 0;
  std::vector<std::size_t> scalar_offsets; // with a stride: each property's offset in an item
  std::vector<std::size_t> item_offsets;   // without: count + 1 offsets of the items in data

  // The byte offset in `data` of property `p` of item `i` (of the end of the data for
  // item `count`, property 0).
  std::size_t offset(std::size_t i, std::size_t p) const;
  // The value of scalar property `p` of item `i`, as a double.
  double value(std::size_t i, std::size_t p) const;
  // Stores `x` into scalar property `p` of item `i`, converted to the property's type.
  void set_value(std::size_t i, std::size_t p, double x);
  // The index of the property called `name`, or `properties.size()` if there is none.
  std::size_t find(const std::string& name) const;
};

struct Ply_file
{
  Ply_encoding encoding = Ply_encoding::ascii;
  // the header's lines between the format line and end_header, as written (comments,
  // obj_info, elements and properties), so that they come back in their order
  std::vector<std::string> header_lines;
  std::vector<Ply_element> elements;
  // where the positions and faces are: the vertex element and its x, y, z; the face
  // element and its list of vertex indices
  std::size_t vertex_element = 0, face_element = 0, face_list = 0;
  std::array<std::size_t, 3> coordinates{{0, 0, 0}};
};

// Reads the PLY file `path` whole (ASCII, or binary of either byte order). Throws
// `File_error` naming the reason when the header is malformed, a property has an unknown
// type, the body is truncated, has values out of their type's range or counts past the
// end of the file, there is no vertex element with float or double x, y, z, or no face
// element with a list of vertex indices in range. Reads every byte once and never
// allocates more than the file's size allows.
Ply_file read_ply_file(const std::string& path);

// Writes `file` to the stream file `path` in `encoding`; false on a write error.
// Floating-point values in ASCII are written in their shortest round-trip form.
bool write_ply_file(const Ply_file& file, Ply_encoding encoding, const std::string& path);

// The positions of the vertex element's items.
std::vector<std::array<double, 3>> ply_positions(const Ply_file& file);

// The faces of the face element's items, each its list of vertex indices.
Face_list ply_faces(const Ply_file& file);

// A PLY file of `positions` and `faces` only, as the tool writes a mesh that was not read
// from a PLY file: double x, y, z and a list of int vertex indices.
Ply_file make_ply_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces);

// Whether the vertex element has normals: real scalar properties nx, ny and nz.
bool has_ply_vertex_normals(const Ply_file& file);

// Replaces the vertex positions, and the vertex normals (nx, ny, nz) when the file has
// them, with `positions` and `normals` (one per vertex; normals may be empty).
void set_ply_vertices(Ply_file& file, const std::vector<std::array<double, 3>>& positions,
                      const std::vector<std::array<double, 3>>& normals);

// Replaces the faces with `faces`, face k taking every other property (colour, ...) of
// the file's face `source_face[k]`; the header's face count follows.
void set_ply_faces(Ply_file& file, const Face_list& faces,
                   const std::vector<std::size_t>& source_face);

// Whether the file holds anything but x, y, z and the faces' vertex indices.
bool has_ply_attributes(const Ply_file& file);

} // namespace fpsmooth

#endif
