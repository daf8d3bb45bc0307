// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"
#include "soup_check.h"


#include <algorithm>
#include <csignal>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace fpsmooth {

std::string lower_extension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

namespace {

void check_readable_file(const std::string& path)
{
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if(!fs::exists(status))
    throw File_error(path, "no such file");
  if(fs::is_directory(status))
    throw File_error(path, "is a folder, not a mesh file");
  std::ifstream probe(path, std::ios::binary);
  if(!probe)
    throw File_error(path, "cannot be opened for reading");
  if(probe.peek() == std::ifstream::traits_type::eof())
    throw File_error(path, "is empty");
}

// What the smoother needs of every file: faces, finite points, indices in range.
void check_soup(const std::string& path, const std::vector<Point>& points, const Polygons& polygons)
{
  if(polygons.empty())
    throw File_error(path, "contains no faces");
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw File_error(path, "has a vertex with a NaN or infinite coordinate");
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw File_error(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " but there are only " + std::to_string(points.size()));
  }
}

// The temporary output being written, for the signal handler to remove: a fixed buffer
// and a flag, since a handler may touch nothing else.
char pending_temporary[4096];
volatile std::sig_atomic_t has_pending_temporary = 0;

extern "C" void remove_temporary_and_die(int signal_number)
{
  if(has_pending_temporary)
    ::unlink(pending_temporary);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// Registers `path` as the temporary to remove if the process is interrupted.
class Pending_temporary
{
public:
  explicit Pending_temporary(const std::string& path)
  {
    const std::size_t n = std::min(path.size(), sizeof pending_temporary - 1);
    std::memcpy(pending_temporary, path.data(), n);
    pending_temporary[n] = '\0';
    has_pending_temporary = 1;
  }
  ~Pending_temporary() { has_pending_temporary = 0; }
  Pending_temporary(const Pending_temporary&) = delete;
  Pending_temporary& operator=(const Pending_temporary&) = delete;
};

// A name in the folder of `path`, hidden and unlikely to exist, with the same extension
// so that CGAL picks the same format.
std::string temporary_sibling(const std::string& path)
{
  const fs::path target(path);
  std::random_device rd;
  const std::string name = "." + target.stem().string() + ".fpsmooth-tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(rd()) + target.extension().string();
  return (target.parent_path() / name).string();
}


} // namespace

bool has_mesh_extension(const std::string& path)
{
  const std::string ext = lower_extension(path);
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

Mesh_file read_mesh_file(const std::string& path)
{
  if(!has_mesh_extension(path))
    throw File_error(path, "unknown extension '" + fs::path(path).extension().string() +
                             "' (expected .off, .obj, .ply or .stl)");
  Mesh_file file;
  const std::string extension = lower_extension(path);
  check_readable_file(path);
  const auto take_points = [&](const std::vector<std::array<double, 3>>& positions) {
    for(const auto& p : positions)
      file.points.emplace_back(p[0], p[1], p[2]);
  };
  if(extension == ".ply")
  {
    file.ply = read_ply_file(path);
    take_points(ply_positions(*file.ply));
    file.polygons = ply_faces(*file.ply);
  }
  else if(extension == ".obj")
  {
    file.obj = read_obj_file(path);
    take_points(file.obj->positions);
    std::vector<std::size_t> polygon;
    for(const auto& face : file.obj->faces)
    {
      polygon.clear();
      for(const Obj_corner& corner : face)
        polygon.push_back(corner.vertex);
      file.polygons.push_back(polygon);
    }
  }
  else if(extension == ".stl")
  {
    file.stl = read_stl_file(path);
    take_points(file.stl->points);
    for(const auto& facet : file.stl->facets)
      file.polygons.push_back({facet[0], facet[1], facet[2]});
  }
  else
  {
    file.off = read_off_file(path);
    take_points(file.off->positions);
    file.polygons = file.off->faces;
  }
  check_soup(path, file.points, file.polygons);
  return file;
}

Mesh read_triangle_mesh(const std::string& path, const Read_options& options)
{
  const Mesh_file file = read_mesh_file(path);
  return make_working_copy(path, file.points, file.polygons, options.report_repair).mesh;
}

void check_output_folder(const std::string& path)
{
  fs::path folder = fs::path(path).parent_path();
  if(folder.empty())
    folder = ".";
  std::error_code ec;
  if(!fs::is_directory(folder, ec))
    throw File_error(path, "the output folder does not exist");
  if(::access(folder.c_str(), W_OK) != 0)
    throw File_error(path, "the output folder is not writable");
  if(fs::is_directory(path, ec))
    throw File_error(path, "is a folder");
}

void check_output_path(const std::string& path)
{
  if(!has_mesh_extension(path))
    throw File_error(path, "unknown output extension '" + fs::path(path).extension().string() +
                             "' (expected .off, .obj, .ply or .stl)");
  check_output_folder(path);
}

void install_interrupt_cleanup()
{
  for(int signal_number : {SIGINT, SIGTERM, SIGHUP})
    std::signal(signal_number, remove_temporary_and_die);
  std::signal(SIGXFSZ, SIG_IGN);
}

void write_file_atomically(const std::string& path, const std::function<bool(const std::string&)>& write)
{
  check_output_folder(path);
  const std::string temporary = temporary_sibling(path);
  const Pending_temporary pending(temporary);
  if(!write(temporary))
  {
    std::remove(temporary.c_str());
    throw File_error(path, "could not be written (disk full or write error)");
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if(ec)
  {
    std::remove(temporary.c_str());
    throw File_error(path, "could not be put in place: " + ec.message());
  }
}

namespace {

// A face of a triangulated output: a face of the file, or a triangle of one of its
// polygons, as positions of corners in the file face `source`.
struct Output_face
{
  std::size_t source;
  std::vector<std::size_t> corners;
};

// The faces written with --triangulate: each polygon the working copy split comes out as
// its triangles, every other face as it was written.
std::vector<Output_face> triangulated_output(const Polygons& polygons, const Working_copy& copy)
{
  const auto corners = triangle_corners(copy, polygons);
  std::vector<std::vector<std::size_t>> triangles_of(polygons.size());
  for(std::size_t t = 0; t < corners.size(); ++t)
    triangles_of[copy.file_face[t]].push_back(t);
  std::vector<Output_face> faces;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() <= 3 || triangles_of[f].empty())
    {
      Output_face face{f, std::vector<std::size_t>(polygons[f].size())};
      std::iota(face.corners.begin(), face.corners.end(), std::size_t(0));
      faces.push_back(std::move(face));
      continue;
    }
    for(std::size_t t : triangles_of[f])
      faces.push_back({f, {corners[t][0], corners[t][1], corners[t][2]}});
  }
  return faces;
}

Polygons vertices_of(const std::vector<Output_face>& faces, const Polygons& polygons)
{
  Polygons result;
  std::vector<std::size_t> polygon;
  for(const Output_face& face : faces)
  {
    polygon.clear();
    for(std::size_t k : face.corners)
      polygon.push_back(polygons[face.source][k]);
    result.push_back(polygon);
  }
  return result;
}

// The PLY encoding to write: the file's, or the one asked for (binary keeps the file's
// byte order when it had one).
Ply_encoding ply_encoding(Ply_encoding file, Output_encoding asked)
{
  if(asked == Output_encoding::ascii)
    return Ply_encoding::ascii;
  if(asked == Output_encoding::binary && file == Ply_encoding::ascii)
    return Ply_encoding::binary_little_endian;
  return file;
}

void write_ply(const Mesh_file& file, const Working_copy& copy, const std::vector<std::array<double, 3>>& positions,
               const std::vector<Output_face>* triangulated, Output_encoding encoding, const std::string& path)
{
  Ply_file out = file.ply ? *file.ply : make_ply_file(positions, file.polygons);
  set_ply_vertices(out, positions,
                   has_ply_vertex_normals(out) ? file_vertex_normals(copy, file.polygons, positions.size())
                                               : std::vector<std::array<double, 3>>());
  if(triangulated)
  {
    std::vector<std::size_t> sources;
    for(const Output_face& face : *triangulated)
      sources.push_back(face.source);
    set_ply_faces(out, vertices_of(*triangulated, file.polygons), sources);
  }
  const Ply_encoding written = ply_encoding(out.encoding, encoding);
  write_file_atomically(path, [&](const std::string& temporary) { return write_ply_file(out, written, temporary); });
}

// What replaces each polygon of a triangulated output (a `Split`: the face, and in its
// member `parts` one part per triangle, made by `make` from the triangle).
template <typename Split, typename Part, typename Make>
std::vector<Split> polygon_splits(const std::vector<Output_face>& triangulated, const Polygons& polygons,
                                  std::vector<Part> Split::*parts, const Make& make)
{
  std::vector<Split> splits;
  for(const Output_face& face : triangulated)
  {
    if(polygons[face.source].size() == face.corners.size())
      continue;
    if(splits.empty() || splits.back().face != face.source)
      splits.push_back({face.source, {}});
    (splits.back().*parts).push_back(make(face));
  }
  return splits;
}

void write_obj(const Obj_file& file, const Polygons& polygons, const std::vector<std::array<double, 3>>& positions,
               const std::vector<Output_face>& triangulated, const std::string& path)
{
  const auto replacements = polygon_splits(triangulated, polygons, &Face_lines::lines, [&](const Output_face& face) {
    const std::vector<std::string> tokens = obj_corner_tokens(file, face.source);
    std::string line = "f";
    for(std::size_t c : face.corners)
      line += " " + tokens[c];
    return line;
  });
  const auto normals = obj_corner_normals(file, positions);
  write_file_atomically(path, [&](const std::string& temporary) {
    return write_obj_file(file, positions, normals, replacements, temporary);
  });
}

void write_off(const Off_file& file, const Polygons& polygons, const std::vector<std::array<double, 3>>& positions,
               const std::vector<std::array<double, 3>>& normals, const std::vector<Output_face>& triangulated,
               const std::string& path)
{
  const auto splits =
    polygon_splits(triangulated, polygons, &Off_face_triangles::triangles, [&](const Output_face& face) {
      const auto& polygon = polygons[face.source];
      return std::array<std::size_t, 3>{{polygon[face.corners[0]], polygon[face.corners[1]], polygon[face.corners[2]]}};
    });
  write_file_atomically(path, [&](const std::string& temporary) {
    return write_off_file(file, positions, normals, splits, temporary);
  });
}

// Whether the file holds more than positions and faces: PLY properties or elements, OBJ
// lines of other kinds or numbers after a vertex's, OFF normals or numbers after a
// vertex's or face's indices, STL attribute bytes.
bool has_attributes(const Mesh_file& file)
{
  if(file.ply)
    return has_ply_attributes(*file.ply);
  if(file.obj)
  {
    for(const std::string& line : file.obj->lines)
    {
      const std::vector<std::string> words = words_of(line);
      if(!words.empty() && ((words[0] != "v" && words[0] != "f") || (words[0] == "v" && words.size() > 4)))
        return true;
    }
    return false;
  }
  if(file.off)
  {
    const Off_file& off = *file.off;
    const std::size_t coordinates = off.homogeneous ? 4 : 3;
    for(std::size_t v = 0; v < off.vertex_line.size(); ++v)
      if(words_of(off.lines[off.vertex_line[v]]).size() > coordinates)
        return true;
    for(std::size_t f = 0; f < off.face_line.size(); ++f)
      if(words_of(off.lines[off.face_line[f]]).size() > off.faces[f].size() + 1)
        return true;
    return false;
  }
  return file.stl && std::any_of(file.stl->attributes.begin(), file.stl->attributes.end(),
                                 [](std::uint16_t a) { return a != 0; });
}

} // namespace

bool writer_reads_file_faces(const Mesh_file& file, const Working_copy& copy, const std::string& path)
{
  return !(lower_extension(path) == ".ply" && file.ply && !copy.triangulated && !has_ply_vertex_normals(*file.ply));
}

void write_mesh_file_atomically(const Mesh_file& file, const Working_copy& copy, const std::string& path,
                                const Write_options& options)
{
  check_output_path(path);
  const std::string ext = lower_extension(path);
  const std::vector<std::array<double, 3>> positions = file_positions(copy, file.points);
  std::vector<Output_face> triangulated;
  const bool triangles = copy.triangulated && (options.triangles || ext == ".stl"); // STL holds triangles only
  if(triangles)
    triangulated = triangulated_output(file.polygons, copy);
  const bool same_format = (ext == ".ply" && file.ply) || (ext == ".obj" && file.obj) || (ext == ".off" && file.off) ||
                           (ext == ".stl" && file.stl);
  if(!same_format && has_attributes(file) && options.report_loss)
    options.report_loss("a " + ext.substr(1) + " file cannot hold the input's other attributes: " +
                        "only positions and faces are written");
  if(ext == ".ply")
    return write_ply(file, copy, positions, triangles ? &triangulated : nullptr, options.encoding, path);
  if(ext == ".obj" && file.obj)
    return write_obj(*file.obj, file.polygons, positions, triangulated, path);
  if(ext == ".off" && file.off)
    return write_off(*file.off, file.polygons, positions, file_vertex_normals(copy, file.polygons, positions.size()),
                     triangulated, path);
  const Polygons faces = triangles ? vertices_of(triangulated, file.polygons) : file.polygons;
  if(ext == ".obj")
    return write_obj(make_obj_file(positions, faces), faces, positions, {}, path);
  if(ext == ".off")
    return write_off(make_off_file(positions, faces), faces, positions, {}, {}, path);
  Stl_file out = file.stl ? *file.stl : make_stl_file(positions, faces);
  if(options.encoding != Output_encoding::same)
    set_stl_encoding(out, options.encoding == Output_encoding::binary);
  write_file_atomically(path, [&](const std::string& temporary) { return write_stl_file(out, positions, temporary); });
}

void write_mesh_atomically(const Mesh& mesh, const std::string& path)
{
  check_output_path(path);
  const std::string ext = lower_extension(path);
  std::vector<std::array<double, 3>> positions;
  for(const Point& p : mesh.points())
    positions.push_back({{p.x(), p.y(), p.z()}});
  Polygons faces;
  std::vector<std::size_t> face;
  for(auto f : mesh.faces())
  {
    face.clear();
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      face.push_back(std::size_t(v));
    faces.push_back(face);
  }
  write_file_atomically(path, [&](const std::string& temporary) {
    if(ext == ".ply")
    {
      const Ply_file file = make_ply_file(positions, faces);
      return write_ply_file(file, file.encoding, temporary);
    }
    if(ext == ".obj")
      return write_obj_file(make_obj_file(positions, faces), positions, {}, {}, temporary);
    if(ext == ".off")
      return write_off_file(make_off_file(positions, faces), positions, {}, {}, temporary);
    return write_stl_file(make_stl_file(positions, faces), positions, temporary);
  });
}

} // namespace fpsmooth
