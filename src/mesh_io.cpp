// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"
#include "soup_check.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>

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

std::int64_t read_big_endian_int32(std::istream& in)
{
  unsigned char b[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(b), 4);
  return std::int32_t(std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3]);
}

// What the header of an OFF file announces, scanned as CGAL 5.5's File_header_OFF scans
// it: character by character, not word by word ("OFF\0BINARY\0..." is a binary header to
// CGAL, one word to a word reader: fuzz/corpus/off_binary_keyword_after_nul).
struct Off_header
{
  bool recognised = false; // an OFF or SKEL keyword: CGAL goes on to read counts
  bool binary = false;
  bool edges = false;      // OFF (not SKEL) headers carry an edge count
  bool plain = false;      // no ST, C, N, 4 or n prefix: three coordinates per vertex
  bool textures = false, colors = false, normals = false, homogeneous = false, dimensional = false;
};

// The next run of letters and digits starting with `first`; like CGAL, consumes the byte
// that ends it and puts it in `ending`.
std::string read_off_keyword(std::istream& in, char first, char& ending)
{
  std::string word(1, first);
  while(word.size() < 41 && in.get(ending) && std::isalnum(static_cast<unsigned char>(ending)))
    word += ending;
  return word;
}

// Skips white space and '#' comment lines; returns the next byte without consuming it.
int peek_after_off_comments(std::istream& in)
{
  char c;
  while((in >> c) && c == '#')
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  if(!in)
    return std::char_traits<char>::eof();
  in.putback(c);
  return static_cast<unsigned char>(c);
}

Off_header scan_off_header(std::istream& in)
{
  Off_header header;
  if(peek_after_off_comments(in) == std::char_traits<char>::eof())
    return header;
  char ending = '\0';
  const std::string keyword = read_off_keyword(in, char(in.get()), ending);
  std::size_t j = 0;
  const auto prefix = [&](const char* letters) {
    const bool found = keyword.compare(j, std::strlen(letters), letters) == 0;
    j += found ? std::strlen(letters) : 0;
    return found;
  };
  header.textures = prefix("ST");
  header.colors = prefix("C");
  header.normals = prefix("N");
  header.homogeneous = prefix("4");
  header.dimensional = prefix("n");
  const std::string kind = keyword.substr(j);
  if(kind != "OFF" && kind != "SKEL")
    return header;
  header.edges = kind == "OFF";
  header.plain = j == 0;
  const int next = peek_after_off_comments(in);
  if(next == std::char_traits<char>::eof())
    return header;
  if(!std::isdigit(next))
  {
    if(read_off_keyword(in, char(in.get()), ending) != "BINARY")
      return header;
    if(ending != '\n')
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    header.binary = true;
  }
  header.recognised = true;
  return header;
}

// The counts of a binary OFF file (big-endian int32 after the "BINARY" line) against its
// size; for plain "OFF" vertices (three float32 each) every face record is walked too.
void check_binary_off_counts(const std::string& path, std::istream& in, const Off_header& header,
                             std::uintmax_t file_size)
{
  if(header.dimensional)
    read_big_endian_int32(in);
  const std::int64_t vertices = read_big_endian_int32(in), faces = read_big_endian_int32(in);
  const std::int64_t edges = header.edges ? read_big_endian_int32(in) : 0; // CGAL doubles it in an int
  const auto fits = [&](std::int64_t bytes) { return bytes >= 0 && std::uintmax_t(bytes) <= file_size; };
  if(!in || vertices < 0 || faces < 0 || !fits(12 * vertices) || !fits(4 * faces) || !fits(edges))
    throw File_error(path, "is malformed: its binary OFF header promises " + std::to_string(vertices) +
                             " vertices and " + std::to_string(faces) + " faces, more than a file of " +
                             std::to_string(file_size) + " bytes can hold");
  if(!header.plain || !header.edges)
    return;
  in.seekg(std::streamoff(12 * vertices), std::ios::cur);
  for(std::int64_t f = 0; f < faces && in; ++f)
  {
    const std::int64_t size = read_big_endian_int32(in);
    if(size < 0 || !fits(4 * size))
      throw File_error(path, "is malformed: binary OFF face " + std::to_string(f) + " promises " +
                               std::to_string(size) + " vertices");
    in.seekg(std::streamoff(4 * size), std::ios::cur);
    const std::int64_t colors = read_big_endian_int32(in);
    if(colors < 0 || !fits(4 * colors))
      throw File_error(path, "is malformed: binary OFF face " + std::to_string(f) + " promises " +
                               std::to_string(colors) + " colour components");
    in.seekg(std::streamoff(4 * colors), std::ios::cur);
  }
}

// Whether the OFF file is binary as CGAL 5.5 reads its header; a binary file's counts
// must fit in the file (CGAL's reader allocates what they promise before reading:
// gigabytes for a header of a few bytes, doc/robustness.md).
bool is_checked_binary_off(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const Off_header header = scan_off_header(in);
  if(!header.recognised || !header.binary)
    return false;
  check_binary_off_counts(path, in, header, std::uintmax_t(fs::file_size(path)));
  return true;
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

bool write_soup_stream(const std::vector<Point>& points, const Polygons& faces, const std::string& path,
                       const std::string& ext)
{
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if(!os)
    return false;
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  if(ext == ".off")
    ok = CGAL::IO::write_OFF(os, points, faces, np);
  else if(ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, points, faces, np);
  os.flush();
  ok = ok && os.good();
  os.close();
  return ok && !os.fail();
}

// Reads a binary OFF file as a polygon soup with CGAL's reader, after the checks that keep
// it from misbehaving on hostile input.
void read_binary_off_soup(const std::string& path, std::vector<Point>& points, Polygons& polygons)
{
  const std::string malformed = "is malformed or truncated: the off reader";
  try
  {
    if(!CGAL::IO::read_OFF(path, points, polygons, CGAL::parameters::verbose(false)))
      throw File_error(path, malformed + " could not parse it");
  }
  catch(const std::bad_alloc&)
  {
    throw File_error(path, "is too large to read into memory (or its counts are absurd)");
  }
  catch(const std::length_error&)
  {
    // CGAL's readers size vectors from the file's counts: a negative count does this
    throw File_error(path, malformed + " met an impossible count");
  }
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
    for(const auto& face : file.obj->faces)
    {
      file.polygons.emplace_back();
      for(const Obj_corner& corner : face)
        file.polygons.back().push_back(corner.vertex);
    }
  }
  else if(extension == ".stl")
  {
    file.stl = read_stl_file(path);
    take_points(file.stl->points);
    for(const auto& facet : file.stl->facets)
      file.polygons.push_back({facet[0], facet[1], facet[2]});
  }
  else if(is_checked_binary_off(path))
    read_binary_off_soup(path, file.points, file.polygons);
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
  result.reserve(faces.size());
  for(const Output_face& face : faces)
  {
    result.emplace_back();
    for(std::size_t k : face.corners)
      result.back().push_back(polygons[face.source][k]);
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
  set_ply_vertices(out, positions, file_vertex_normals(copy, file.points.size()));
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

// The lines that replace each polygon of a triangulated output, `line` making the line
// of one triangle from its polygon and its corners' positions in it.
std::vector<Face_lines> triangle_lines(const std::vector<Output_face>& triangulated, const Polygons& polygons,
                                       const std::function<std::string(const Output_face&)>& line)
{
  std::vector<Face_lines> replacements;
  for(const Output_face& face : triangulated)
  {
    if(polygons[face.source].size() == face.corners.size())
      continue;
    if(replacements.empty() || replacements.back().face != face.source)
      replacements.push_back({face.source, {}});
    replacements.back().lines.push_back(line(face));
  }
  return replacements;
}

void write_obj(const Obj_file& file, const Polygons& polygons, const std::vector<std::array<double, 3>>& positions,
               const std::vector<Output_face>& triangulated, const std::string& path)
{
  const auto replacements = triangle_lines(triangulated, polygons, [&](const Output_face& face) {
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
  const auto replacements = triangle_lines(triangulated, polygons, [&](const Output_face& face) {
    std::string line = std::to_string(face.corners.size());
    for(std::size_t c : face.corners)
      line += " " + std::to_string(polygons[face.source][c]);
    return line + off_face_attributes(file, face.source);
  });
  write_file_atomically(path, [&](const std::string& temporary) {
    return write_off_file(file, positions, normals, replacements, temporary);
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
  if(ext == ".ply")
    return write_ply(file, copy, positions, triangles ? &triangulated : nullptr, options.encoding, path);
  if(ext == ".obj" && file.obj)
    return write_obj(*file.obj, file.polygons, positions, triangulated, path);
  const Polygons faces = triangles ? vertices_of(triangulated, file.polygons) : file.polygons;
  if(ext == ".off" && file.off)
    return write_off(*file.off, file.polygons, positions, file_vertex_normals(copy, file.points.size()), triangulated,
                     path);
  if(has_attributes(file) && !(ext == ".stl" && file.stl) && options.report_loss)
    options.report_loss("a " + ext.substr(1) + " file cannot hold the input's other attributes: " +
                        "only positions and faces are written");
  if(ext == ".stl")
  {
    Stl_file out = file.stl ? *file.stl : make_stl_file(positions, faces);
    if(options.encoding != Output_encoding::same)
      set_stl_encoding(out, options.encoding == Output_encoding::binary);
    write_file_atomically(path, [&](const std::string& temporary) { return write_stl_file(out, positions, temporary); });
    return;
  }
  std::vector<Point> points;
  points.reserve(positions.size());
  for(const auto& p : positions)
    points.emplace_back(p[0], p[1], p[2]);
  write_file_atomically(path, [&](const std::string& temporary) { return write_soup_stream(points, faces, temporary, ext); });
}

void write_mesh_atomically(const Mesh& mesh, const std::string& path)
{
  check_output_path(path);
  const std::string ext = lower_extension(path);
  std::vector<Point> points(mesh.points().begin(), mesh.points().end());
  std::vector<std::array<double, 3>> positions;
  for(const Point& p : points)
    positions.push_back({{p.x(), p.y(), p.z()}});
  Polygons faces;
  for(auto f : mesh.faces())
  {
    faces.emplace_back();
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      faces.back().push_back(std::size_t(v));
  }
  write_file_atomically(path, [&](const std::string& temporary) {
    if(ext == ".ply")
    {
      const Ply_file file = make_ply_file(positions, faces);
      return write_ply_file(file, file.encoding, temporary);
    }
    if(ext == ".stl")
      return write_stl_file(make_stl_file(positions, faces), positions, temporary);
    return write_soup_stream(points, faces, temporary, ext);
  });
}

} // namespace fpsmooth
