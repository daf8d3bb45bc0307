// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "obj_file.h"
#include "file_error.h"
#include "number_text.h"
#include "buffered_output.h"
#include "text_lines.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace fpsmooth {

namespace {

[[noreturn]] void throw_at(const std::string& path, std::size_t line, const std::string& what)
{
  throw File_error(path, "line " + std::to_string(line + 1) + ": " + what);
}

// One index of a corner, 0-based: "3" absolute (checked once the whole file is read, as a
// face may come before its vertices), "-2" relative to the `count` read so far; false if
// it is not a number, is 0 or is relative to nothing.
bool resolve_index(const std::string& text, std::size_t count, long long& index)
{
  long long i = 0;
  if(!parse_integer(text, i) || i == 0)
    return false;
  index = i > 0 ? i - 1 : (long long)(count) + i;
  return index >= 0;
}

// Every corner names a vertex, texture coordinate and normal of the file.
void check_corners(const std::string& path, const Obj_file& file, std::size_t textures)
{
  for(std::size_t f = 0; f < file.faces.size(); ++f)
    for(const Obj_corner& corner : file.faces[f])
      if(corner.vertex >= file.positions.size() || corner.texture >= (long long)(textures) ||
         corner.normal >= (long long)(file.normal_line.size()))
        throw_at(path, file.face_line[f], "a face corner names a vertex, texture coordinate or normal the file " +
                                            std::string("does not have (") + std::to_string(file.positions.size()) +
                                            " vertices, " + std::to_string(textures) + " texture coordinates, " +
                                            std::to_string(file.normal_line.size()) + " normals)");
}

Obj_corner read_corner(const std::string& path, std::size_t line, const std::string& token, std::size_t vertices,
                       std::size_t textures, std::size_t normals)
{
  const std::size_t first = token.find('/');
  const std::size_t second = first == std::string::npos ? std::string::npos : token.find('/', first + 1);
  const std::string parts[3] = {token.substr(0, first),
                                first == std::string::npos ? "" : token.substr(first + 1, second - first - 1),
                                second == std::string::npos ? "" : token.substr(second + 1)};
  Obj_corner corner;
  long long v = 0;
  if(!resolve_index(parts[0], vertices, v))
    throw_at(path, line, "the face corner '" + token.substr(0, 40) + "' has no vertex index");
  corner.vertex = std::size_t(v);
  if(!parts[1].empty() && !resolve_index(parts[1], textures, corner.texture))
    throw_at(path, line, "the face corner '" + token.substr(0, 40) + "' has a bad texture coordinate index");
  if(!parts[2].empty() && !resolve_index(parts[2], normals, corner.normal))
    throw_at(path, line, "the face corner '" + token.substr(0, 40) + "' has a bad normal index");
  return corner;
}

} // namespace

Obj_file read_obj_file(const std::string& path)
{
  Obj_file file;
  file.lines = split_lines(read_whole_file(path));
  std::size_t textures = 0;
  for(std::size_t number = 0; number < file.lines.size(); ++number)
  {
    const std::vector<std::string> words = words_of(file.lines[number]);
    const std::string keyword = words.empty() ? "" : words[0];
    if(keyword == "v")
    {
      std::array<double, 3> p{{0, 0, 0}};
      if(words.size() < 4 || !parse_real(words[1], p[0]) || !parse_real(words[2], p[1]) || !parse_real(words[3], p[2]))
        throw_at(path, number, "a vertex needs three numbers");
      file.vertex_line.push_back(number);
      file.positions.push_back(p);
    }
    else if(keyword == "vt")
      ++textures;
    else if(keyword == "vn")
      file.normal_line.push_back(number);
    else if(keyword == "f")
    {
      if(words.size() < 4)
        throw_at(path, number, "a face needs three corners");
      std::vector<Obj_corner> corners;
      for(std::size_t k = 1; k < words.size(); ++k)
        corners.push_back(read_corner(path, number, words[k], file.positions.size(), textures, file.normal_line.size()));
      file.face_line.push_back(number);
      file.faces.push_back(std::move(corners));
    }
  }
  check_corners(path, file, textures);
  return file;
}

Obj_file make_obj_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces)
{
  Obj_file file;
  file.positions = positions;
  for(std::size_t v = 0; v < positions.size(); ++v)
  {
    file.vertex_line.push_back(file.lines.size());
    file.lines.push_back("v");
  }
  for(const auto& face : faces)
  {
    std::string line = "f";
    std::vector<Obj_corner> corners;
    for(std::size_t v : face)
    {
      line += " " + std::to_string(v + 1);
      corners.push_back({v, -1, -1});
    }
    file.face_line.push_back(file.lines.size());
    file.lines.push_back(line);
    file.faces.push_back(std::move(corners));
  }
  return file;
}

std::vector<std::string> obj_corner_tokens(const Obj_file& file, std::size_t f)
{
  std::vector<std::string> words = words_of(file.lines[file.face_line[f]]);
  words.erase(words.begin());
  return words;
}

std::vector<std::array<double, 3>> obj_corner_normals(const Obj_file& file,
                                                      const std::vector<std::array<double, 3>>& positions)
{
  std::vector<std::array<double, 3>> sum(file.normal_line.size(), {{0, 0, 0}});
  for(const auto& face : file.faces)
  {
    // Newell's normal: twice the area times the unit normal, for any simple polygon
    std::array<double, 3> n{{0, 0, 0}};
    for(std::size_t k = 0; k < face.size(); ++k)
    {
      const auto& a = positions[face[k].vertex];
      const auto& b = positions[face[(k + 1) % face.size()].vertex];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    for(const Obj_corner& corner : face)
      if(corner.normal >= 0)
        for(int i = 0; i < 3; ++i)
          sum[std::size_t(corner.normal)][i] += n[i];
  }
  for(auto& n : sum)
  {
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& c : n)
      c = length > 0 ? c / length : 0.0;
  }
  return sum;
}

bool write_obj_file(const Obj_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Face_lines>& face_replacements, const std::string& path)
{
  Buffered_output output(path);
  if(!output.is_open())
    return false;
  // what each line becomes: 0 as written, 1 a vertex, 2 a normal, 3 replaced
  std::vector<unsigned char> kind(file.lines.size(), 0);
  std::vector<std::size_t> item(file.lines.size(), 0);
  for(std::size_t v = 0; v < file.vertex_line.size(); ++v)
    kind[file.vertex_line[v]] = 1, item[file.vertex_line[v]] = v;
  for(std::size_t n = 0; n < file.normal_line.size(); ++n)
    if(n < normals.size() && (normals[n][0] != 0 || normals[n][1] != 0 || normals[n][2] != 0))
      kind[file.normal_line[n]] = 2, item[file.normal_line[n]] = n;
  for(std::size_t r = 0; r < face_replacements.size(); ++r)
    kind[file.face_line[face_replacements[r].face]] = 3, item[file.face_line[face_replacements[r].face]] = r;
  std::string& out = output.buffer();
  const auto put_triple = [&](const char* keyword, const std::array<double, 3>& x) {
    out += keyword;
    for(double c : x)
    {
      out += ' ';
      append_shortest(out, c);
    }
  };
  for(std::size_t l = 0; l < file.lines.size(); ++l)
  {
    const std::string& line = file.lines[l];
    if(kind[l] == 1)
    {
      put_triple("v", positions[item[l]]);
      out.append(line, after_words(line, 4), std::string::npos); // w or colours, and a '\r'
    }
    else if(kind[l] == 2)
    {
      put_triple("vn", normals[item[l]]);
      if(!line.empty() && line.back() == '\r')
        out += '\r';
    }
    else if(kind[l] == 3)
    {
      const auto& lines = face_replacements[item[l]].lines;
      for(std::size_t k = 0; k < lines.size(); ++k)
        out += (k ? "\n" : "") + lines[k];
    }
    else
      out += line;
    out += '\n';
    output.flush_when_full();
  }
  return output.close();
}

} // namespace fpsmooth
