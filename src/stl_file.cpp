// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "stl_file.h"
#include "file_error.h"
#include "number_text.h"
#include "text_lines.h"
#include "buffered_output.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <numeric>
#include <sstream>

namespace fpsmooth {

namespace {

// Welds the facets' corners (three per facet, in order) into the file's points: the same
// coordinates, the same point, numbered in the order first met. Sorting, not hashing, so
// that the same file always gives the same numbering.
void weld_corners(const std::string& path, const std::vector<std::array<double, 3>>& corners, Stl_file& file)
{
  for(const auto& p : corners)
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw File_error(path, "has a vertex with a NaN or infinite coordinate");
  std::vector<std::size_t> order(corners.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return corners[a] < corners[b]; });
  std::vector<std::size_t> first(corners.size()); // the first corner with the same coordinates
  for(std::size_t k = 0; k < order.size(); ++k)
    first[order[k]] = (k > 0 && corners[order[k]] == corners[order[k - 1]]) ? first[order[k - 1]] : order[k];
  std::vector<std::size_t> point(corners.size());
  file.points.clear();
  file.facets.assign(corners.size() / 3, {{0, 0, 0}});
  for(std::size_t c = 0; c < corners.size(); ++c)
  {
    if(first[c] == c)
    {
      point[c] = file.points.size();
      file.points.push_back(corners[c]);
    }
    file.facets[c / 3][c % 3] = point[first[c]];
  }
}

std::uint32_t little_endian_uint32(const unsigned char* p)
{
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

float little_endian_float(const unsigned char* p)
{
  const std::uint32_t bits = little_endian_uint32(p);
  float value;
  std::memcpy(&value, &bits, 4);
  return value;
}

void put_little_endian_uint32(std::string& out, std::uint32_t v)
{
  for(int k = 0; k < 4; ++k)
    out += char((v >> (8 * k)) & 0xff);
}

void put_little_endian_float(std::string& out, float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  put_little_endian_uint32(out, bits);
}

bool is_binary(const std::string& bytes)
{
  if(bytes.size() < 84)
    return false;
  const std::uint64_t count = little_endian_uint32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
  return bytes.size() == 84 + 50 * count;
}

// Reads the header, the corners (into `corners_out`) and the attribute bytes.
void read_binary(const std::string& bytes, Stl_file& file, std::vector<std::array<double, 3>>& corners_out)
{
  const auto* in = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t count = little_endian_uint32(in + 80);
  file.binary = true;
  file.header = bytes.substr(0, 80);
  std::vector<std::array<double, 3>>& corners = corners_out;
  corners.reserve(3 * std::size_t(count));
  file.attributes.reserve(count);
  for(std::uint32_t f = 0; f < count; ++f)
  {
    const unsigned char* record = in + 84 + 50 * std::size_t(f);
    for(int k = 0; k < 3; ++k)
    {
      const unsigned char* corner = record + 12 * (k + 1);
      corners.push_back({{little_endian_float(corner), little_endian_float(corner + 4), little_endian_float(corner + 8)}});
    }
    file.attributes.push_back(std::uint16_t(record[48] | record[49] << 8));
  }
}

// Reads the ASCII grammar word by word: solid NAME, then facets, then endsolid.
void read_ascii(const std::string& path, const std::string& bytes, Stl_file& file,
                std::vector<std::array<double, 3>>& corners)
{
  std::istringstream in(bytes);
  std::string line;
  std::size_t number = 0;
  const auto fail = [&](const std::string& what) {
    throw File_error(path, "is malformed: ASCII STL line " + std::to_string(number) + ": " + what);
  };
  const auto next_words = [&](std::vector<std::string>& words) {
    words.clear();
    while(words.empty() && std::getline(in, line))
    {
      ++number;
      std::istringstream w(line);
      for(std::string word; w >> word;)
        words.push_back(word);
    }
    return !words.empty();
  };
  std::vector<std::string> words;
  bool in_solid = false;
  std::size_t facets = 0;
  while(next_words(words))
  {
    if(!in_solid)
    {
      if(words[0] != "solid")
        fail("expected 'solid'");
      if(!line.empty() && line.back() == '\r')
        line.pop_back();
      file.solid_lines.push_back(line.substr(line.find_first_not_of(" \t")));
      file.solid_first.push_back(facets);
      in_solid = true;
      continue;
    }
    if(words[0] == "endsolid")
    {
      in_solid = false;
      continue;
    }
    if(words[0] != "facet")
      fail("expected 'facet' or 'endsolid'");
    if(!next_words(words) || words[0] != "outer")
      fail("expected 'outer loop'");
    for(int k = 0; k < 3; ++k)
    {
      std::array<double, 3> p{{0, 0, 0}};
      if(!next_words(words) || words[0] != "vertex" || words.size() < 4 || !parse_real(words[1], p[0]) ||
         !parse_real(words[2], p[1]) || !parse_real(words[3], p[2]))
        fail("expected 'vertex X Y Z'");
      corners.push_back(p);
    }
    if(!next_words(words) || words[0] != "endloop")
      fail("expected 'endloop' (only triangles are STL facets)");
    if(!next_words(words) || words[0] != "endfacet")
      fail("expected 'endfacet'");
    ++facets;
  }
  if(in_solid && facets == 0)
    fail("the file ends inside its solid");
}

std::array<double, 3> unit_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                  const std::array<double, 3>& c)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  std::array<double, 3> n{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for(double& x : n)
    x = length > 0 ? x / length : 0.0;
  return n;
}

void append_triple(std::string& out, const char* keyword, const std::array<double, 3>& x)
{
  out += keyword;
  for(double c : x)
  {
    out += ' ';
    append_shortest(out, c);
  }
  out += '\n';
}

// Writes the "solid NAME" line of solid `s`, after the "endsolid NAME" of the one before.
void open_solid(std::string& out, const Stl_file& file, std::size_t s)
{
  if(s > 0)
    out += "end" + file.solid_lines[s - 1] + "\n";
  out += file.solid_lines[s] + "\n";
}

} // namespace

Stl_file read_stl_file(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  Stl_file file;
  std::vector<std::array<double, 3>> corners;
  if(is_binary(bytes))
    read_binary(bytes, file, corners);
  else if(bytes.compare(0, 5, "solid") == 0)
    read_ascii(path, bytes, file, corners);
  else
    throw File_error(path, "is not an STL file: not 'solid' text, and its size is not that of a binary STL with the "
                           "facet count it holds");
  weld_corners(path, corners, file);
  if(file.facets.empty())
    throw File_error(path, "contains no faces");
  return file;
}

bool write_stl_file(const Stl_file& file, const std::vector<std::array<double, 3>>& positions, const std::string& path)
{
  Buffered_output output(path);
  if(!output.is_open())
    return false;
  std::string& out = output.buffer();
  if(file.binary)
  {
    out = file.header;
    put_little_endian_uint32(out, std::uint32_t(file.facets.size()));
  }
  std::size_t solid = 0;
  for(std::size_t f = 0; f < file.facets.size(); ++f)
  {
    const auto& t = file.facets[f];
    const std::array<double, 3> n = unit_normal(positions[t[0]], positions[t[1]], positions[t[2]]);
    if(file.binary)
    {
      for(const auto& x : {n, positions[t[0]], positions[t[1]], positions[t[2]]})
        for(double c : x)
          put_little_endian_float(out, float(c));
      out += char(file.attributes[f] & 0xff);
      out += char(file.attributes[f] >> 8);
    }
    else
    {
      for(; solid < file.solid_first.size() && file.solid_first[solid] == f; ++solid)
        open_solid(out, file, solid);
      append_triple(out, "facet normal", n);
      out += "outer loop\n";
      for(std::size_t v : t)
        append_triple(out, "vertex", positions[v]);
      out += "endloop\nendfacet\n";
    }
    output.flush_when_full();
  }
  if(!file.binary)
  {
    for(; solid < file.solid_lines.size(); ++solid) // solids without facets
      open_solid(out, file, solid);
    out += "end" + file.solid_lines.back() + "\n";
  }
  return output.close();
}

void set_stl_encoding(Stl_file& file, bool binary)
{
  file.binary = binary;
  if(binary && file.header.size() != 80)
  {
    file.header = "binary STL written by fpsmooth";
    file.header.resize(80, ' ');
  }
  if(binary)
    file.attributes.resize(file.facets.size(), 0);
  if(!binary && file.solid_lines.empty())
  {
    file.solid_lines = {"solid fpsmooth"};
    file.solid_first = {0};
  }
}

Stl_file make_stl_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces)
{
  Stl_file file;
  file.points = positions;
  for(const auto& face : faces) // a fan of triangles for a polygon
    for(std::size_t k = 2; k < face.size(); ++k)
      file.facets.push_back({{face[0], face[k - 1], face[k]}});
  set_stl_encoding(file, false);
  return file;
}

} // namespace fpsmooth
