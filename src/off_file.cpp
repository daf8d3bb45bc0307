// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "off_file.h"
#include "file_error.h"
#include "number_text.h"
#include "text_lines.h"
#include "buffered_output.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

namespace fpsmooth {

namespace {

// Reads the lines of `file` from `next` on, skipping blank and comment-only ones.
class Record_reader
{
public:
  explicit Record_reader(const Off_file& file) : file_(file) {}

  // The words of the next record, and its line in `line`; false at the end.
  bool next(std::vector<std::string>& words, std::size_t& line)
  {
    for(; next_ < file_.lines.size(); ++next_)
    {
      words = words_of(file_.lines[next_]);
      if(!words.empty())
      {
        line = next_++;
        return true;
      }
    }
    return false;
  }

private:
  const Off_file& file_;
  std::size_t next_ = 0;
};

// Reads the prefixes of an OFF keyword ([ST][C][N][4][n]OFF); false if it is not one.
bool read_keyword(const std::string& path, const std::string& keyword, Off_file& file)
{
  std::size_t j = 0;
  const auto prefix = [&](const char* letters) {
    const std::string p(letters);
    const bool found = keyword.compare(j, p.size(), p) == 0;
    j += found ? p.size() : 0;
    return found;
  };
  file.textures = prefix("ST");
  file.colors = prefix("C");
  file.normals = prefix("N");
  file.homogeneous = prefix("4");
  if(prefix("n"))
    throw File_error(path, "is an nOFF file (points of any dimension), which is not read");
  return keyword.substr(j) == "OFF";
}

[[noreturn]] void throw_at(const std::string& path, std::size_t line, const std::string& what)
{
  throw File_error(path, "is malformed: line " + std::to_string(line + 1) + ": " + what);
}

// A count of the header: a non-negative integer.
long long read_count(const std::string& path, std::size_t line, const std::string& word)
{
  long long n = -1;
  if(!parse_integer(word, n) || n < 0)
    throw_at(path, line, "the count '" + word.substr(0, 40) + "' is not a number");
  return n;
}

void read_vertex(const std::string& path, std::size_t line, const std::vector<std::string>& words, Off_file& file)
{
  const std::size_t coordinates = file.homogeneous ? 4 : 3;
  double x[4] = {0, 0, 0, 1};
  if(words.size() < coordinates + (file.normals ? 3 : 0))
    throw_at(path, line, "a vertex has " + std::to_string(words.size()) + " numbers, fewer than its kind needs");
  for(std::size_t k = 0; k < coordinates; ++k)
    if(!parse_real(words[k], x[k]))
      throw_at(path, line, "the coordinate '" + words[k].substr(0, 40) + "' is not a number");
  if(file.homogeneous && !(x[3] != 0))
    throw_at(path, line, "a 4OFF vertex has the weight 0");
  file.positions.push_back({{x[0] / x[3], x[1] / x[3], x[2] / x[3]}});
  if(file.homogeneous)
    file.weights.push_back(x[3]);
}

void read_face(const std::string& path, std::size_t line, const std::vector<std::string>& words, Off_file& file)
{
  long long n = -1;
  if(!parse_integer(words[0], n) || n < 0 || std::size_t(n) > words.size() - 1)
    throw_at(path, line, "OFF face " + std::to_string(file.faces.size()) + " promises " + words[0].substr(0, 40) +
                           " vertices and lists " + std::to_string(words.size() - 1));
  std::vector<std::size_t> face(static_cast<std::size_t>(n));
  for(std::size_t k = 0; k < face.size(); ++k)
  {
    long long v = -1;
    if(!parse_integer(words[k + 1], v) || v < 0 || std::size_t(v) >= file.positions.size())
      throw_at(path, line, "the index '" + words[k + 1].substr(0, 40) + "' names no vertex (there are " +
                             std::to_string(file.positions.size()) + ")");
    face[k] = std::size_t(v);
  }
  file.faces.push_back(std::move(face));
}

// Reads the ASCII records after the keyword, which `records` has just read into `words`.
void read_ascii(const std::string& path, std::size_t file_size, Record_reader& records, std::vector<std::string>& words,
                std::size_t& line, Off_file& file)
{
  words.erase(words.begin());
  if(words.empty() && !records.next(words, line))
    throw File_error(path, "is malformed or truncated: its OFF header has no counts");
  if(words.size() < 2)
    throw_at(path, line, "the OFF counts need a vertex and a face count");
  file.count_line = line;
  const long long vertex_count = read_count(path, line, words[0]), face_count = read_count(path, line, words[1]);
  if(std::size_t(vertex_count) > file_size || std::size_t(face_count) > file_size) // each record takes bytes
    throw File_error(path, "is malformed: its OFF header promises " + std::to_string(vertex_count) + " vertices and " +
                             std::to_string(face_count) + " faces, more than a file of " + std::to_string(file_size) +
                             " bytes can hold");
  const std::size_t vertices = std::size_t(vertex_count), faces = std::size_t(face_count);
  // the next record, the k-th of `count` records of `what`
  const auto next_record = [&](std::size_t k, std::size_t count, const char* what) {
    if(!records.next(words, line))
      throw File_error(path, "is malformed or truncated: its OFF header promises " + std::to_string(count) + " " +
                               what + " and the file ends after " + std::to_string(k));
  };
  for(std::size_t v = 0; v < vertices; ++v)
  {
    next_record(v, vertices, "vertices");
    read_vertex(path, line, words, file);
    file.vertex_line.push_back(line);
  }
  for(std::size_t f = 0; f < faces; ++f)
  {
    next_record(f, faces, "faces");
    read_face(path, line, words, file);
    file.face_line.push_back(line);
  }
}

// Big-endian 32-bit values of a binary OFF body, read within its bytes.
class Binary_reader
{
public:
  Binary_reader(const std::string& path, const std::string& bytes, std::size_t position)
    : path_(path), bytes_(bytes), position_(position)
  {}

  std::size_t position() const { return position_; }
  std::size_t remaining() const { return bytes_.size() - position_; }

  std::uint32_t next(const char* what)
  {
    if(remaining() < 4)
      throw File_error(path_, std::string("is malformed or truncated: its binary OFF body ends in ") + what);
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data()) + position_;
    position_ += 4;
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
  }

  // A count: non-negative, and `size` bytes each of them fit in what is left.
  std::size_t count(const char* what, std::size_t size)
  {
    const auto n = std::int32_t(next(what));
    if(n < 0 || std::size_t(n) > remaining() / size)
      throw File_error(path_, "is malformed: its binary OFF " + std::string(what) + " is " + std::to_string(n) +
                                ", more than the " + std::to_string(remaining()) + " bytes left can hold");
    return std::size_t(n);
  }

  float next_float(const char* what)
  {
    const std::uint32_t bits = next(what);
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
  }

private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t position_;
};

void put_big_endian(std::string& out, std::uint32_t v)
{
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

void put_big_endian_float(std::string& out, float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  put_big_endian(out, bits);
}

// Reads the binary body that starts at `start`: the counts, the vertices' floats, the
// faces' records (count, indices, colour count, colour floats).
void read_binary(const std::string& path, const std::string& bytes, std::size_t start, Off_file& file)
{
  file.binary = true;
  file.binary_header = bytes.substr(0, start);
  file.vertex_floats = (file.homogeneous ? 4 : 3) + (file.normals ? 3 : 0) + (file.colors ? 4 : 0) +
                       (file.textures ? 2 : 0);
  Binary_reader in(path, bytes, start);
  const std::size_t vertices = in.count("vertex count", 4 * file.vertex_floats);
  const std::size_t faces = in.count("face count", 8);
  file.edges = std::int32_t(in.next("edge count"));
  file.vertex_values.reserve(vertices * file.vertex_floats);
  for(std::size_t v = 0; v < vertices; ++v)
  {
    float x[4] = {0, 0, 0, 1};
    for(std::size_t k = 0; k < file.vertex_floats; ++k)
    {
      const float value = in.next_float("a vertex");
      file.vertex_values.push_back(value);
      if(k < (file.homogeneous ? 4u : 3u))
        x[k] = value;
    }
    if(!(x[3] != 0))
      throw File_error(path, "is malformed: binary 4OFF vertex " + std::to_string(v) + " has the weight 0");
    file.positions.push_back({{double(x[0]) / x[3], double(x[1]) / x[3], double(x[2]) / x[3]}});
    if(file.homogeneous)
      file.weights.push_back(x[3]);
  }
  const std::size_t first_face = in.position();
  for(std::size_t f = 0; f < faces; ++f)
  {
    file.face_offsets.push_back(in.position() - first_face);
    std::vector<std::size_t> face(in.count("face size", 4));
    for(std::size_t& v : face)
    {
      v = in.next("a face");
      if(v >= vertices)
        throw File_error(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " but there are only " + std::to_string(vertices));
    }
    const std::size_t colors = in.count("face colour count", 4);
    for(std::size_t k = 0; k < colors; ++k)
      in.next("a face colour");
    file.faces.push_back(std::move(face));
  }
  file.face_offsets.push_back(in.position() - first_face);
  file.face_bytes = bytes.substr(first_face, in.position() - first_face);
}

// The vertex's coordinates as written: times its weight w in 4OFF.
std::array<double, 4> written_coordinates(const Off_file& file, std::size_t v, const std::array<double, 3>& position)
{
  const double w = file.homogeneous ? file.weights[v] : 1.0;
  return {{position[0] * w, position[1] * w, position[2] * w, w}};
}

// Appends vertex `v`'s line: its coordinates (and w in 4OFF), its normal in NOFF, then
// the rest of its line as written.
void append_vertex_line(std::string& out, const Off_file& file, std::size_t v, const std::array<double, 3>& position,
                        const std::array<double, 3>& normal)
{
  const std::string& line = file.lines[file.vertex_line[v]];
  const std::array<double, 4> x = written_coordinates(file, v, position);
  for(std::size_t k = 0; k < (file.homogeneous ? 4u : 3u); ++k)
  {
    append_shortest(out, x[k]);
    out += ' ';
  }
  for(int k = 0; file.normals && k < 3; ++k)
  {
    append_shortest(out, normal[k]);
    out += ' ';
  }
  out.pop_back();
  out.append(line, after_words(line, (file.homogeneous ? 4 : 3) + (file.normals ? 3 : 0)), std::string::npos);
}

// Appends vertex `v`'s floats: coordinates and normal new, the rest as read.
void append_vertex_record(std::string& out, const Off_file& file, std::size_t v, const std::array<double, 3>& position,
                          const std::array<double, 3>& normal)
{
  const std::array<double, 4> x = written_coordinates(file, v, position);
  const std::size_t coordinates = file.homogeneous ? 4 : 3;
  for(std::size_t k = 0; k < file.vertex_floats; ++k)
  {
    double value = file.vertex_values[v * file.vertex_floats + k];
    if(k < coordinates)
      value = x[k];
    else if(file.normals && k < coordinates + 3)
      value = normal[k - coordinates];
    put_big_endian_float(out, float(value));
  }
}

// The counts line with the face count `faces`: the vertex count and whatever follows
// the face count as written.
std::string with_face_count(const std::string& line, std::size_t faces)
{
  const std::vector<std::string> words = words_of(line);
  const std::size_t keyword = words.size() >= 3 && words[0].find("OFF") != std::string::npos ? 1 : 0;
  std::string out;
  for(std::size_t k = 0; k < keyword; ++k)
    out += words[k] + " ";
  out += words[keyword] + " " + std::to_string(faces);
  return out + line.substr(after_words(line, keyword + 2));
}

// Appends the triangles of `split` in the encoding of `file`, each with its face's colour.
void append_triangles(std::string& out, const Off_file& file, const Off_face_triangles& split)
{
  const std::size_t f = split.face, n = file.faces[f].size();
  for(const auto& t : split.triangles)
    if(file.binary)
    {
      put_big_endian(out, 3);
      for(std::size_t v : t)
        put_big_endian(out, std::uint32_t(v));
      const std::size_t colour = file.face_offsets[f] + 4 * (n + 1); // the colour count and colour
      out.append(file.face_bytes, colour, file.face_offsets[f + 1] - colour);
    }
    else
    {
      const std::string& line = file.lines[file.face_line[f]];
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
             line.substr(after_words(line, n + 1)) + "\n";
    }
}

bool write_binary(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                  const std::vector<std::array<double, 3>>& normals, const std::vector<Off_face_triangles>& splits,
                  Buffered_output& output)
{
  std::string& out = output.buffer();
  std::size_t faces = file.faces.size();
  std::vector<const Off_face_triangles*> split_of(file.faces.size(), nullptr);
  for(const Off_face_triangles& split : splits)
  {
    split_of[split.face] = &split;
    faces += split.triangles.size() - 1;
  }
  out += file.binary_header;
  put_big_endian(out, std::uint32_t(positions.size()));
  put_big_endian(out, std::uint32_t(faces));
  put_big_endian(out, std::uint32_t(file.edges));
  for(std::size_t v = 0; v < positions.size(); ++v)
  {
    append_vertex_record(out, file, v, positions[v], file.normals ? normals[v] : std::array<double, 3>{{0, 0, 0}});
    output.flush_when_full();
  }
  for(std::size_t f = 0; f < file.faces.size(); ++f)
  {
    if(split_of[f])
      append_triangles(out, file, *split_of[f]);
    else
      out.append(file.face_bytes, file.face_offsets[f], file.face_offsets[f + 1] - file.face_offsets[f]);
    output.flush_when_full();
  }
  return output.close();
}

bool write_ascii(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                 const std::vector<std::array<double, 3>>& normals, const std::vector<Off_face_triangles>& splits,
                 Buffered_output& output)
{
  // what each line becomes: its vertex, its triangles, or (none of them) itself
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> vertex_of(file.lines.size(), none), split_of(file.lines.size(), none);
  for(std::size_t v = 0; v < file.vertex_line.size(); ++v)
    vertex_of[file.vertex_line[v]] = v;
  std::size_t faces = file.faces.size();
  for(std::size_t s = 0; s < splits.size(); ++s)
  {
    split_of[file.face_line[splits[s].face]] = s;
    faces += splits[s].triangles.size() - 1;
  }
  std::string& out = output.buffer();
  for(std::size_t l = 0; l < file.lines.size(); ++l)
  {
    if(vertex_of[l] != none)
      append_vertex_line(out, file, vertex_of[l], positions[vertex_of[l]],
                         file.normals ? normals[vertex_of[l]] : std::array<double, 3>{{0, 0, 0}});
    else if(split_of[l] != none)
    {
      append_triangles(out, file, splits[split_of[l]]);
      out.pop_back();
    }
    else if(l == file.count_line && !splits.empty())
      out += with_face_count(file.lines[l], faces);
    else
      out += file.lines[l];
    out += '\n';
    output.flush_when_full();
  }
  return output.close();
}

} // namespace

Off_file read_off_file(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  Off_file file;
  // the keyword's line: "OFF BINARY" (and prefixes) starts a binary body on the next line
  std::size_t start = 0, end = 0;
  std::vector<std::string> words;
  for(; start < bytes.size() && words.empty(); start = end + 1)
  {
    end = std::min(bytes.find('\n', start), bytes.size());
    words = words_of(bytes.substr(start, end - start));
  }
  if(words.empty() || !read_keyword(path, words[0], file))
    throw File_error(path, "is malformed: it does not start with an OFF keyword");
  if(words.size() >= 2 && words[1] == "BINARY")
  {
    read_binary(path, bytes, std::min(end + 1, bytes.size()), file);
    return file;
  }
  file.lines = split_lines(bytes);
  Record_reader records(file);
  std::size_t line = 0;
  records.next(words, line);
  read_ascii(path, bytes.size(), records, words, line, file);
  return file;
}

Off_file make_off_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces)
{
  Off_file file;
  file.positions = positions;
  file.faces = faces;
  file.lines = {"OFF", std::to_string(positions.size()) + " " + std::to_string(faces.size()) + " 0"};
  file.count_line = 1;
  for(std::size_t v = 0; v < positions.size(); ++v)
  {
    file.vertex_line.push_back(file.lines.size());
    file.lines.push_back("0 0 0");
  }
  for(const auto& face : faces)
  {
    std::string line = std::to_string(face.size());
    for(std::size_t v : face)
      line += " " + std::to_string(v);
    file.face_line.push_back(file.lines.size());
    file.lines.push_back(line);
  }
  return file;
}

bool write_off_file(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Off_face_triangles>& splits,
                    const std::string& path)
{
  Buffered_output output(path);
  if(!output.is_open())
    return false;
  return file.binary ? write_binary(file, positions, normals, splits, output)
                     : write_ascii(file, positions, normals, splits, output);
}

} // namespace fpsmooth
