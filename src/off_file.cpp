// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "off_file.h"
#include "file_error.h"
#include "number_text.h"
#include "text_lines.h"
#include "buffered_output.h"

#include <cmath>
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
  prefix("ST");
  prefix("C");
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

} // namespace

Off_file read_off_file(const std::string& path)
{
  Off_file file;
  file.lines = read_text_lines(path);
  std::size_t file_size = 0;
  for(const std::string& text : file.lines)
    file_size += text.size() + 1;
  Record_reader records(file);
  std::vector<std::string> words;
  std::size_t line = 0;
  if(!records.next(words, line) || !read_keyword(path, words[0], file))
    throw File_error(path, "is malformed: it does not start with an OFF keyword");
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
  return file;
}

std::string off_face_attributes(const Off_file& file, std::size_t f)
{
  const std::string& line = file.lines[file.face_line[f]];
  return line.substr(after_words(line, file.faces[f].size() + 1));
}

namespace {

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

// Appends vertex `v`'s line: its coordinates (times its weight w, which follows them, in
// 4OFF), its normal in NOFF, then the rest of its line as written.
void append_vertex(std::string& out, const Off_file& file, std::size_t v, const std::array<double, 3>& position,
                   const std::array<double, 3>& normal)
{
  const std::string& line = file.lines[file.vertex_line[v]];
  const double w = file.homogeneous ? file.weights[v] : 1.0;
  for(int k = 0; k < 3; ++k)
  {
    append_shortest(out, position[k] * w);
    out += ' ';
  }
  if(file.homogeneous)
  {
    append_shortest(out, w);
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

} // namespace

bool write_off_file(const Off_file& file, const std::vector<std::array<double, 3>>& positions,
                    const std::vector<std::array<double, 3>>& normals, const std::vector<Face_lines>& face_replacements,
                    const std::string& path)
{
  Buffered_output out(path);
  if(!out.is_open())
    return false;
  // what each line becomes: its vertex, its replacement, or (none of them) itself
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> vertex_of(file.lines.size(), none), replacement_of(file.lines.size(), none);
  for(std::size_t v = 0; v < file.vertex_line.size(); ++v)
    vertex_of[file.vertex_line[v]] = v;
  std::size_t faces = file.faces.size();
  for(std::size_t r = 0; r < face_replacements.size(); ++r)
  {
    replacement_of[file.face_line[face_replacements[r].face]] = r;
    faces += face_replacements[r].lines.size() - 1;
  }
  for(std::size_t l = 0; l < file.lines.size(); ++l)
  {
    std::string& text = out.buffer();
    if(vertex_of[l] != none)
      append_vertex(text, file, vertex_of[l], positions[vertex_of[l]],
                    file.normals ? normals[vertex_of[l]] : std::array<double, 3>{{0, 0, 0}});
    else if(replacement_of[l] != none)
      for(std::size_t k = 0; k < face_replacements[replacement_of[l]].lines.size(); ++k)
        text += (k ? "\n" : "") + face_replacements[replacement_of[l]].lines[k];
    else if(l == file.count_line && !face_replacements.empty())
      text += with_face_count(file.lines[l], faces);
    else
      text += file.lines[l];
    text += '\n';
    out.flush_when_full();
  }
  return out.close();
}

} // namespace fpsmooth
