// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"
#include "soup_check.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
namespace PMP = CGAL::Polygon_mesh_processing;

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

using Polygons = std::vector<std::vector<std::size_t>>;

// A count read as a double from a header, printed as an integer when it is one.
std::string token_count(double count)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", count);
  return buffer;
}

// Headers CGAL 5.5's PLY reader does not survive are refused before CGAL sees them
// (fuzz/corpus/ply_*): a "property" before any "element" (it indexes the last element of an
// empty list), vertex coordinates x, y, z of a type other than float or double (it
// dereferences a failed cast), an element count that is not a plain number or belongs to
// an element without properties (it reads "-5" as 2^64 - 5 and loops over items that
// consume no input, and properties of unknown types, which it drops silently), and lists
// with 32-bit counts (it allocates what each count claims). Like CGAL, the first line is
// the signature and the second the format, whatever words they hold: "element ascii 1"
// on the second line is a format to CGAL, so a property after it has no element
// (fuzz/corpus/ply_element_on_format_line).
void check_ply_header(const std::string& path)
{
  const auto file_size = std::uintmax_t(fs::file_size(path));
  std::ifstream in(path, std::ios::binary);
  std::string line, element;
  bool has_element = false;
  std::size_t element_properties = 0, element_count = 0;
  auto check_element_end = [&] {
    if(has_element && element_properties == 0 && element_count > 0)
      throw File_error(path, "is malformed: its PLY element '" + element + "' has items but no properties");
  };
  for(std::size_t number = 0; std::getline(in, line) && number < 10000; ++number)
  {
    if(number < 2)
      continue; // the signature and format lines, which CGAL checks
    std::istringstream words(line);
    std::string keyword, type, name, count;
    words >> keyword;
    if(keyword == "end_header")
    {
      check_element_end();
      return;
    }
    if(keyword == "element")
    {
      check_element_end();
      words >> element >> count;
      if(count.empty() || count.size() > 19 || count.find_first_not_of("0123456789") != std::string::npos)
        throw File_error(path, "is malformed: its PLY element '" + element + "' has the count '" + count + "'");
      has_element = true;
      element_properties = 0;
      element_count = std::stoull(count);
      if(element_count > file_size) // every item takes at least a byte
        throw File_error(path, "is malformed: its PLY header promises " + count + " " + element +
                                 " items, more than a file of " + std::to_string(file_size) + " bytes can hold");
    }
    else if(keyword == "property")
    {
      if(!has_element)
        throw File_error(path, "is malformed: its PLY header has a property before any element");
      ++element_properties;
      words >> type >> name;
      static const char* const types[] = {"char",  "uchar",  "short", "ushort", "int",   "uint",
                                          "float", "double", "int8",  "uint8",  "int16", "uint16",
                                          "int32", "uint32", "float32", "float64"};
      const auto known = [](const std::string& t) { return std::find(std::begin(types), std::end(types), t) != std::end(types); };
      if(type == "list") // property list <count type> <item type> <name>
      {
        const std::string count_type = name;
        std::string item_type;
        words >> item_type >> name;
        if(!known(item_type))
          throw File_error(path, "is malformed: its PLY list property '" + name + "' has the unknown type '" + item_type + "'");
        // CGAL sizes each list from its count before reading it: a 32-bit count lets one
        // item claim 2^32 entries (16 GB); 8- and 16-bit counts keep a list under 256 KB
        static const char* const small_counts[] = {"char", "uchar", "int8", "uint8", "short", "ushort", "int16", "uint16"};
        if(std::find(std::begin(small_counts), std::end(small_counts), count_type) == std::end(small_counts))
          throw File_error(path, "has a PLY list property '" + name + "' with a count of type '" + count_type +
                                   "'; only 8- and 16-bit list counts are read");
      }
      else if(!known(type))
        throw File_error(path, "is malformed: its PLY property '" + name + "' has the unknown type '" + type + "'");
      const bool coordinate = (element == "vertex" || element == "vertices") && (name == "x" || name == "y" || name == "z");
      const bool real = type == "float" || type == "float32" || type == "double" || type == "float64";
      if(coordinate && !real)
        throw File_error(path, "has vertex coordinates of type '" + type + "'; only float and double are read");
    }
  }
  throw File_error(path, "is malformed or truncated: its PLY header does not end");
}

// Skips blank lines and '#' comment lines, then reads the next line without its comment:
// how CGAL's OFF scanner reads each vertex and face record.
bool next_off_record(std::istream& in, std::string& record)
{
  while(std::getline(in, record))
  {
    record = record.substr(0, record.find('#'));
    if(record.find_first_not_of(" \t\r") != std::string::npos)
      return true;
  }
  return false;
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

// The numbers of an OFF record, read as CGAL reads them: up to the first word that is not one.
std::vector<double> off_record_numbers(const std::string& record)
{
  std::istringstream words(record);
  std::vector<double> numbers;
  for(double value; words >> value;)
    numbers.push_back(value);
  return numbers;
}

// CGAL 5.5 reads the colour of a COFF record from the numbers left after the coordinates
// (or the indices) without checking how many there are, and once one record has a colour
// it reads one from every later record (fuzz/corpus/off_coff_truncated_records): the colour must be 3 or 4
// components, or one index into its 149-entry colour map, on every record after the first
// coloured one.
void check_off_color(const std::string& path, const std::string& what, const std::vector<double>& numbers,
                     std::size_t first, bool& colored)
{
  const std::size_t components = numbers.size() - first;
  const bool index = components == 1 && numbers[first] >= 0 && numbers[first] < 149;
  if(components == 0 && !colored)
    return;
  if(components != 3 && components != 4 && !index)
    throw File_error(path, "is malformed: " + what + " has " + std::to_string(components) +
                             " colour components (a COFF colour is 3 or 4 numbers, or one colour-map index 0 to 148)");
  colored = true;
}

// CGAL 5.5 reads a missing COFF record as one with a huge number of colour entries and
// reads them past the end (fuzz/corpus/off_coff_truncated_records): a file that ends
// before its records do is refused here, whatever its header.
[[noreturn]] void throw_truncated(const std::string& path, const std::string& what, std::size_t promised,
                                  std::size_t found)
{
  throw File_error(path, "is malformed or truncated: its OFF header promises " + std::to_string(promised) + " " +
                           what + " and the file ends after " + std::to_string(found));
}

// Walks the vertex and face records of an ASCII OFF file: each face's size must fit in the
// indices its line holds, and a COFF record must hold its coordinates, normal and colour.
void check_off_records(const std::string& path, std::istream& in, const Off_header& header, std::size_t vertices,
                       std::size_t faces)
{
  const std::size_t coordinates = (header.homogeneous ? 4 : 3) * (header.normals ? 2 : 1);
  bool vertex_colored = false, face_colored = false;
  std::string record;
  for(std::size_t v = 0; v < vertices; ++v)
  {
    if(!next_off_record(in, record))
      throw_truncated(path, "vertices", vertices, v);
    const std::vector<double> numbers = off_record_numbers(record);
    if(header.colors && numbers.size() < coordinates)
      throw File_error(path, "is malformed: OFF vertex " + std::to_string(v) + " has " +
                               std::to_string(numbers.size()) + " numbers, fewer than its header promises");
    if(header.colors)
      check_off_color(path, "OFF vertex " + std::to_string(v), numbers, coordinates, vertex_colored);
  }
  for(std::size_t f = 0; f < faces; ++f)
  {
    if(!next_off_record(in, record))
      throw_truncated(path, "faces", faces, f);
    const std::vector<double> numbers = off_record_numbers(record);
    const double size = numbers.empty() ? 0 : numbers[0];
    const std::size_t listed = numbers.empty() ? 0 : numbers.size() - 1;
    if(!(size >= 0 && size <= double(listed)))
      throw File_error(path, "is malformed: OFF face " + std::to_string(f) + " promises " + token_count(size) +
                               " vertices and lists " + std::to_string(listed));
    if(header.colors)
      check_off_color(path, "OFF face " + std::to_string(f), numbers, std::size_t(size) + 1, face_colored);
  }
}

// CGAL 5.5's OFF reader allocates what the file's counts promise before reading it: one
// face list per announced face, one index per announced face size (doc/robustness.md:
// gigabytes for a header of a few bytes). Every count must fit in the file: the
// vertex and face counts, and each face's size in the indices its line actually holds.
void check_off_counts(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const auto file_size = std::uintmax_t(fs::file_size(path));
  const Off_header header = scan_off_header(in);
  if(!header.recognised)
    return; // not an OFF header: CGAL's reader refuses it
  if(header.binary)
    return check_binary_off_counts(path, in, header, file_size);
  if(header.textures) // before the counts: a truncated header must not skip this (off_texture_short_record)
    throw File_error(path, "has texture coordinates (an ST header), which CGAL 5.5's OFF reader reads from "
                           "uninitialised indices; remove the ST prefix and the texture columns");
  // the counts as CGAL reads them, one integer at a time ("5 0+1" is 5, 0 and +1, not two
  // counts: fuzz/corpus/off_stoff_counts_run_together); wider than CGAL's int, so that a
  // count past its range gets the message below
  long long counts[3] = {0, 0, 0};
  for(int k = header.dimensional ? -1 : 0; k < (header.edges ? 3 : 2); ++k)
  {
    long long n = 0;
    if(!(in >> n))
      return; // CGAL's header reader fails here too
    if(k >= 0)
      counts[k] = n;
  }
  const auto bound = static_cast<long long>(file_size);
  if(!(counts[0] >= 0 && counts[0] <= bound && counts[1] >= 0 && counts[1] <= bound && counts[2] >= 0 &&
       counts[2] <= bound)) // CGAL doubles the edge count in an int
    throw File_error(path, "is malformed: its OFF header promises " + std::to_string(counts[0]) + " vertices and " +
                             std::to_string(counts[1]) + " faces, more than a file of " + std::to_string(file_size) +
                             " bytes can hold");
  check_off_records(path, in, header, std::size_t(counts[0]), std::size_t(counts[1]));
}
void check_soup(const std::string& path, const std::vector<Point>& points, const Polygons& polygons,
                bool triangulate)
{
  if(polygons.empty())
    throw File_error(path, "contains no faces");
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw File_error(path, "has a vertex with a NaN or infinite coordinate");
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() > 3 && !triangulate)
      throw File_error(path, "face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) +
                               " vertices; only triangle meshes are supported (--triangulate splits polygons)");
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw File_error(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " but there are only " + std::to_string(points.size()));
  }
}

// "3 points removed, ": `n` with the singular or plural noun, or nothing when n = 0.
std::string count_of(std::size_t n, const std::string& one, const std::string& many, const std::string& verb)
{
  return n == 0 ? std::string() : std::to_string(n) + " " + (n == 1 ? one : many) + " " + verb + ", ";
}

// CGAL's soup repair (merges duplicate points, drops degenerate and duplicate faces and
// unreferenced points) and orientation (flips faces, splits non-manifold vertices).
void repair_soup(const std::string& path, std::vector<Point>& points, Polygons& polygons,
                 const Read_options& options)
{
  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  const std::size_t points_repaired = points.size(), polygons_repaired = polygons.size();
  const bool oriented = PMP::orient_polygon_soup(points, polygons);
  if(polygons.empty() || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw File_error(path, "is not a manifold surface and could not be repaired into one");
  if(!options.report_repair)
    return;
  std::string what = "not a clean oriented manifold mesh, repaired with CGAL's polygon-soup repair: ";
  what += count_of(points_before - points_repaired, "duplicate or unreferenced point", "duplicate or unreferenced points",
                   "removed");
  what += count_of(polygons_before - polygons_repaired, "degenerate or duplicate face", "degenerate or duplicate faces",
                   "removed");
  if(!oriented)
    what += count_of(points.size() - points_repaired, "point", "points", "added to split non-manifold vertices");
  what += "faces oriented consistently";
  options.report_repair(what);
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

bool write_mesh_stream(const Mesh& mesh, const std::string& path, const std::string& ext)
{
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if(!os)
    return false;
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  if(ext == ".off")
    ok = CGAL::IO::write_OFF(os, mesh, np);
  else if(ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, mesh, np);
  else if(ext == ".ply")
    ok = CGAL::IO::write_PLY(os, mesh, np.use_binary_mode(true));
  else if(ext == ".stl")
    ok = CGAL::IO::write_STL(os, mesh, np.use_binary_mode(false));
  os.flush();
  ok = ok && os.good();
  os.close();
  return ok && !os.fail();
}

// Whether face `f` is a simple polygon as CGAL's triangulate_faces sees it: projected
// along its compute_face_normal(), with the orientation predicate of
// Projection_traits_3 that the constrained triangulation uses (a non-planar pentagon
// simple when seen along a coordinate axis crosses itself along its normal, and the
// triangulation dereferences a null face: fuzz/corpus/obj_triangulate_skew_pentagon). Edges that touch, overlap or
// cross, and corners that fold back, make it not simple; so does a null normal.
bool is_simple_polygon(const Mesh& mesh, Mesh::Face_index f)
{
  const Vector normal = PMP::compute_face_normal(f, mesh);
  if(normal == CGAL::NULL_VECTOR)
    return false;
  const auto orientation = CGAL::Projection_traits_3<Kernel>(normal).orientation_2_object();
  const auto in_plane = [&](const Vector& w) { return w - ((w * normal) / (normal * normal)) * normal; };
  // p, collinear with the segment ab in the projection, lies on it
  const auto on_segment = [&](const Point& a, const Point& b, const Point& p) {
    const double t = in_plane(p - a) * in_plane(b - a);
    return t >= 0 && t <= in_plane(b - a).squared_length();
  };
  const auto segments_meet = [&](const Point& a, const Point& b, const Point& d, const Point& e) {
    const CGAL::Orientation o[4] = {orientation(a, b, d), orientation(a, b, e), orientation(d, e, a),
                                    orientation(d, e, b)};
    if(o[0] != o[1] && o[2] != o[3] && std::find(std::begin(o), std::end(o), CGAL::COLLINEAR) == std::end(o))
      return true;
    return (o[0] == CGAL::COLLINEAR && on_segment(a, b, d)) || (o[1] == CGAL::COLLINEAR && on_segment(a, b, e)) ||
           (o[2] == CGAL::COLLINEAR && on_segment(d, e, a)) || (o[3] == CGAL::COLLINEAR && on_segment(d, e, b));
  };
  std::vector<Point> q;
  for(auto h : halfedges_around_face(mesh.halfedge(f), mesh))
    q.push_back(mesh.point(mesh.target(h)));
  const std::size_t k = q.size();
  for(std::size_t i = 0; i < k; ++i)
  {
    const Point &a = q[i], &b = q[(i + 1) % k], &c = q[(i + 2) % k];
    if(orientation(a, b, c) == CGAL::COLLINEAR && !(in_plane(b - a) * in_plane(c - b) > 0))
      return false; // folds back, or repeats a point
    for(std::size_t j = i + 2; j < k; ++j)
      if((j + 1) % k != i && segments_meet(a, b, q[j], q[(j + 1) % k]))
        return false; // the edge before a, which shares a, is skipped
  }
  return true;
}

// Splits the polygons of `mesh` into triangles with CGAL's triangulate_faces, after
// refusing what it does not survive: a polygon that is not simple in its own plane (no
// area, or edges crossing) breaks or throws in its projected triangulation
// (fuzz/corpus/obj_triangulate_crossing_polygon); two polygons sharing two edges can both
// get the same diagonal, which leaves an invalid halfedge structure
// (obj_triangulate_duplicate_diagonal).
void triangulate_polygons(const std::string& path, Mesh& mesh)
{
  for(auto f : mesh.faces())
    if(mesh.degree(f) > 3 && !is_simple_polygon(mesh, f))
      throw File_error(path, "face " + std::to_string(std::size_t(f)) +
                               " is not a simple polygon (no area, or crossing edges) and cannot be triangulated");
  bool triangulated = false;
  try
  {
    triangulated = PMP::triangulate_faces(mesh);
  }
  catch(const std::exception&)
  {
  }
  if(!triangulated || !CGAL::is_valid_polygon_mesh(mesh))
    throw File_error(path, "has polygons that could not be triangulated into a valid mesh");
}

// Reads the file as a polygon soup with CGAL's reader for its extension, after the
// checks that keep CGAL's readers from misbehaving on hostile input.
void read_soup(const std::string& path, std::vector<Point>& points, Polygons& polygons)
{
  check_readable_file(path);
  const std::string extension = lower_extension(path);
  if(extension == ".ply")
    check_ply_header(path);
  if(extension == ".off")
    check_off_counts(path);
  const std::string malformed = "is malformed or truncated: the " + extension.substr(1) + " reader";
  try
  {
    if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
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

Mesh read_triangle_mesh(const std::string& path, const Read_options& options)
{
  if(!has_mesh_extension(path))
    throw File_error(path, "unknown extension '" + fs::path(path).extension().string() +
                             "' (expected .off, .obj, .ply or .stl)");
  std::vector<Point> points;
  Polygons polygons;
  read_soup(path, points, polygons);
  check_soup(path, points, polygons, options.triangulate);
  if(!is_polygon_soup_a_polygon_mesh(polygons, points.size()))
    repair_soup(path, points, polygons, options);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(!CGAL::is_triangle_mesh(mesh))
  {
    const std::size_t faces_before = mesh.num_faces();
    triangulate_polygons(path, mesh);
    if(options.report_repair)
      options.report_repair("triangulated its polygons: " + std::to_string(faces_before) + " faces became " +
                            std::to_string(mesh.num_faces()) + " triangles");
  }
  return mesh;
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

void write_mesh_atomically(const Mesh& mesh, const std::string& path)
{
  check_output_path(path);
  const std::string ext = lower_extension(path);
  write_file_atomically(path, [&](const std::string& temporary) { return write_mesh_stream(mesh, temporary, ext); });
}

} // namespace fpsmooth
