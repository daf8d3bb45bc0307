// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The words of a line of a text mesh file (OBJ, OFF), for readers that keep every line
// as written and rewrite only some words of some lines.
#ifndef FPSMOOTH_TEXT_LINES_H
#define FPSMOOTH_TEXT_LINES_H

#include "file_error.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace fpsmooth {

// The bytes of the file `path`, read once.
inline std::string read_whole_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw File_error(path, "cannot be opened for reading");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(size > 0 ? std::size_t(size) : 0, '\0');
  if(!in.read(bytes.data(), std::streamsize(bytes.size())))
    throw File_error(path, "could not be read");
  return bytes;
}

// The lines of `text` from `first` on, without their '\n'.
inline std::vector<std::string> split_lines(const std::string& text, std::size_t first = 0)
{
  std::vector<std::string> lines;
  while(first < text.size())
  {
    const std::size_t end = std::min(text.find('\n', first), text.size());
    lines.push_back(text.substr(first, end - first));
    first = end + 1;
  }
  return lines;
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The blank-separated words of `line`, up to a '#' comment.
inline std::vector<std::string> words_of(const std::string& line)
{
  std::vector<std::string> words;
  std::size_t i = 0;
  while(i < line.size())
  {
    while(i < line.size() && is_blank(line[i]))
      ++i;
    if(i >= line.size() || line[i] == '#')
      break;
    const std::size_t start = i;
    while(i < line.size() && !is_blank(line[i]))
      ++i;
    words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Where the text after the first `n` words of `line` starts.
inline std::size_t after_words(const std::string& line, std::size_t n)
{
  std::size_t i = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    while(i < line.size() && is_blank(line[i]))
      ++i;
    while(i < line.size() && !is_blank(line[i]))
      ++i;
  }
  return i;
}

// What a writer puts in place of the line of face `face`: its triangles, say.
struct Face_lines
{
  std::size_t face;
  std::vector<std::string> lines;
};

} // namespace fpsmooth

#endif
