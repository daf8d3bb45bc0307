// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ply_file.h"
#include "file_error.h"
#include "number_text.h"
#include "text_lines.h"
#include "buffered_output.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace fpsmooth {

namespace {

std::size_t size_of(Ply_type type)
{
  static const std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[static_cast<int>(type)];
}

// Reverses the bytes of one value of `n` bytes (1, 2, 4 or 8).
void reverse_bytes(unsigned char* p, std::size_t n)
{
  switch(n)
  {
  case 2: std::swap(p[0], p[1]); break;
  case 4: std::swap(p[0], p[3]); std::swap(p[1], p[2]); break;
  case 8: std::swap(p[0], p[7]); std::swap(p[1], p[6]); std::swap(p[2], p[5]); std::swap(p[3], p[4]); break;
  default: break;
  }
}

bool is_real(Ply_type type) { return type == Ply_type::float32 || type == Ply_type::float64; }

// The type a header names, by either of its names; false if it names none.
bool parse_type(const std::string& name, Ply_type& type)
{
  static const char* const names[][2] = {{"char", "int8"},   {"uchar", "uint8"}, {"short", "int16"},
                                         {"ushort", "uint16"}, {"int", "int32"},   {"uint", "uint32"},
                                         {"float", "float32"}, {"double", "float64"}};
  for(int k = 0; k < 8; ++k)
    if(name == names[k][0] || name == names[k][1])
    {
      type = static_cast<Ply_type>(k);
      return true;
    }
  return false;
}

const char* encoding_name(Ply_encoding encoding)
{
  switch(encoding)
  {
  case Ply_encoding::ascii: return "ascii";
  case Ply_encoding::binary_little_endian: return "binary_little_endian";
  default: return "binary_big_endian";
  }
}

bool machine_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// Whether values of `encoding` are stored in the other byte order than the machine's.
bool is_swapped(Ply_encoding encoding)
{
  return encoding != Ply_encoding::ascii &&
         (encoding == Ply_encoding::binary_little_endian) != machine_is_little_endian();
}

double load(const unsigned char* p, Ply_type type)
{
  switch(type)
  {
  case Ply_type::int8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
  case Ply_type::uint8: return *p;
  case Ply_type::int16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
  case Ply_type::uint16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
  case Ply_type::int32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
  case Ply_type::uint32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
  case Ply_type::float32: { float v; std::memcpy(&v, p, 4); return v; }
  default: { double v; std::memcpy(&v, p, 8); return v; }
  }
}

template <typename T>
void store_as(unsigned char* p, T v)
{
  std::memcpy(p, &v, sizeof v);
}

// The limits of an integer type, as doubles.
void integer_range(Ply_type type, double& low, double& high)
{
  static const double lows[] = {-128, 0, -32768, 0, -2147483648.0, 0};
  static const double highs[] = {127, 255, 32767, 65535, 2147483647.0, 4294967295.0};
  low = lows[static_cast<int>(type)];
  high = highs[static_cast<int>(type)];
}

// Stores `x` as `type`: integers rounded and clamped to their range, floats clamped to
// the largest finite float (a float cannot hold more; NaN stays NaN).
void store(unsigned char* p, Ply_type type, double x)
{
  if(type == Ply_type::float64)
    return store_as(p, x);
  if(type == Ply_type::float32)
  {
    const double top = double((std::numeric_limits<float>::max)());
    return store_as(p, std::isnan(x) ? std::numeric_limits<float>::quiet_NaN() : float(std::clamp(x, -top, top)));
  }
  double low, high;
  integer_range(type, low, high);
  const double v = std::isnan(x) ? 0.0 : std::clamp(std::round(x), low, high);
  switch(type)
  {
  case Ply_type::int8: return store_as(p, std::int8_t(v));
  case Ply_type::uint8: return store_as(p, std::uint8_t(v));
  case Ply_type::int16: return store_as(p, std::int16_t(v));
  case Ply_type::uint16: return store_as(p, std::uint16_t(v));
  case Ply_type::int32: return store_as(p, std::int32_t(v));
  default: return store_as(p, std::uint32_t(v));
  }
}

// Reverses the bytes of each value of item `i` (lists: the count, then each entry; the
// count is read before it is swapped when `count_is_foreign`, after otherwise).
void swap_item(Ply_element& e, std::size_t i, bool count_is_foreign)
{
  unsigned char* p = e.data.data() + e.offset(i, 0);
  for(const Ply_property& property : e.properties)
  {
    std::size_t items = 1;
    if(property.is_list)
    {
      const std::size_t n = size_of(property.count_type);
      if(!count_is_foreign)
        items = std::size_t(load(p, property.count_type));
      reverse_bytes(p, n);
      if(count_is_foreign)
        items = std::size_t(load(p, property.count_type));
      p += n;
    }
    const std::size_t n = size_of(property.type);
    for(std::size_t k = 0; k < items; ++k, p += n)
      reverse_bytes(p, n);
  }
}

// ---------------------------------------------------------------- header

struct Header
{
  Ply_file file;
  std::size_t body = 0; // the offset of the first byte after end_header's line
};

std::string strip_carriage_return(std::string line)
{
  if(!line.empty() && line.back() == '\r')
    line.pop_back();
  return line;
}

void add_property(const std::string& path, Ply_element& element, std::istringstream& words)
{
  Ply_property property;
  std::string type;
  words >> type;
  if(type == "list")
  {
    std::string count_type, item_type;
    words >> count_type >> item_type >> property.name;
    property.is_list = true;
    if(!parse_type(count_type, property.count_type) || is_real(property.count_type))
      throw File_error(path, "is malformed: its PLY list property '" + property.name +
                               "' has the count type '" + count_type + "' (an integer type is needed)");
    type = item_type;
  }
  else
    words >> property.name;
  if(property.name.empty())
    throw File_error(path, "is malformed: a PLY property line has no name");
  if(!parse_type(type, property.type))
    throw File_error(path, "is malformed: its PLY property '" + property.name + "' has the unknown type '" + type + "'");
  element.properties.push_back(property);
}

// Reads the header of `bytes`: "ply", the format line, then comment, obj_info, element
// and property lines up to end_header.
Header read_header(const std::string& path, const std::string& bytes)
{
  Header header;
  std::size_t position = 0, number = 0;
  const auto next_line = [&](std::string& line) {
    if(position >= bytes.size() || number >= 100000)
      throw File_error(path, "is malformed or truncated: its PLY header does not end");
    const std::size_t end = std::min(bytes.find('\n', position), bytes.size());
    line = strip_carriage_return(bytes.substr(position, end - position));
    position = std::min(end + 1, bytes.size());
    ++number;
  };
  std::string line;
  next_line(line);
  if(line != "ply")
    throw File_error(path, "is not a PLY file: it does not start with the line 'ply'");
  next_line(line);
  std::istringstream format_words(line);
  std::string keyword, format, version;
  format_words >> keyword >> format >> version;
  if(keyword != "format" || version.empty())
    throw File_error(path, "is malformed: its PLY format line is '" + line + "'");
  if(format == "ascii")
    header.file.encoding = Ply_encoding::ascii;
  else if(format == "binary_little_endian")
    header.file.encoding = Ply_encoding::binary_little_endian;
  else if(format == "binary_big_endian")
    header.file.encoding = Ply_encoding::binary_big_endian;
  else
    throw File_error(path, "has the unknown PLY format '" + format + "'");
  std::vector<Ply_element>& elements = header.file.elements;
  for(;;)
  {
    next_line(line);
    std::istringstream words(line);
    keyword.clear();
    words >> keyword;
    if(keyword == "end_header")
    {
      if(line != "end_header") // the body starts after its line: nothing may follow on it
        throw File_error(path, "is malformed: its PLY header ends with the line '" + line.substr(0, 40) + "'");
      break;
    }
    header.file.header_lines.push_back(line);
    if(keyword == "comment" || keyword == "obj_info" || keyword.empty())
      continue;
    if(keyword == "element")
    {
      Ply_element element;
      std::string count;
      words >> element.name >> count;
      if(count.empty() || count.size() > 19 || count.find_first_not_of("0123456789") != std::string::npos)
        throw File_error(path, "is malformed: its PLY element '" + element.name + "' has the count '" + count + "'");
      element.count = std::stoull(count);
      if(element.count > bytes.size()) // every item takes at least a byte
        throw File_error(path, "is malformed: its PLY header promises " + count + " " + element.name +
                                 " items, more than a file of " + std::to_string(bytes.size()) + " bytes can hold");
      elements.push_back(std::move(element));
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        throw File_error(path, "is malformed: its PLY header has a property before any element");
      add_property(path, elements.back(), words);
    }
    else
      throw File_error(path, "is malformed: its PLY header has the line '" + line + "'");
  }
  for(const Ply_element& element : elements)
    if(element.properties.empty() && element.count > 0)
      throw File_error(path, "is malformed: its PLY element '" + element.name + "' has items but no properties");
  header.body = position;
  return header;
}

// ---------------------------------------------------------------- body

// Sets the stride and property offsets of an element without lists.
void lay_out(Ply_element& e)
{
  const bool has_list = std::any_of(e.properties.begin(), e.properties.end(),
                                    [](const Ply_property& p) { return p.is_list; });
  if(has_list)
    return;
  for(const Ply_property& property : e.properties)
  {
    e.scalar_offsets.push_back(e.stride);
    e.stride += size_of(property.type);
  }
}

// Gives an element with lists a stride and fixed property offsets, in place of its item
// offsets, when every item has lists of the same lengths (the faces of a triangle mesh):
// 8 bytes less per item.
void lay_out_uniform_items(Ply_element& e)
{
  if(e.stride > 0 || e.count == 0)
    return;
  std::vector<std::size_t> lengths, offsets; // of item 0
  std::size_t at = 0;
  for(const Ply_property& property : e.properties)
  {
    offsets.push_back(at);
    std::size_t items = 1;
    if(property.is_list)
    {
      items = std::size_t(load(e.data.data() + at, property.count_type));
      at += size_of(property.count_type);
    }
    lengths.push_back(items);
    at += items * size_of(property.type);
  }
  const std::size_t size = at;
  for(std::size_t i = 0; i < e.count; ++i)
  {
    if(e.item_offsets[i + 1] - e.item_offsets[i] != size)
      return;
    for(std::size_t p = 0; p < e.properties.size(); ++p)
      if(e.properties[p].is_list &&
         std::size_t(load(e.data.data() + e.item_offsets[i] + offsets[p], e.properties[p].count_type)) != lengths[p])
        return;
  }
  e.stride = size;
  e.scalar_offsets = std::move(offsets);
  std::vector<std::size_t>().swap(e.item_offsets);
}

[[noreturn]] void throw_truncated(const std::string& path, const Ply_element& e, std::size_t item)
{
  throw File_error(path, "is malformed or truncated: its PLY body ends in " + e.name + " item " +
                           std::to_string(item) + " of " + std::to_string(e.count));
}

// Reads a binary element from `bytes` at `position`.
void read_binary_element(const std::string& path, const std::string& bytes, std::size_t& position,
                         Ply_element& e, bool swapped)
{
  const auto* in = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t available = bytes.size() - position;
  if(e.stride > 0)
  {
    if(e.count > available / e.stride)
      throw_truncated(path, e, available / e.stride);
    e.data.assign(in + position, in + position + e.count * e.stride);
    position += e.count * e.stride;
  }
  else
  {
    const std::size_t start = position;
    e.item_offsets.reserve(e.count + 1);
    for(std::size_t i = 0; i < e.count; ++i)
    {
      e.item_offsets.push_back(position - start);
      for(const Ply_property& property : e.properties)
      {
        std::size_t items = 1;
        if(property.is_list)
        {
          const std::size_t n = size_of(property.count_type);
          if(bytes.size() - position < n)
            throw_truncated(path, e, i);
          unsigned char count[8];
          std::memcpy(count, in + position, n);
          if(swapped)
            reverse_bytes(count, n);
          const double c = load(count, property.count_type);
          if(c < 0)
            throw File_error(path, "is malformed: PLY " + e.name + " item " + std::to_string(i) +
                                     " has a list of " + std::to_string(std::int64_t(c)) + " entries");
          items = std::size_t(c);
          position += n;
        }
        const std::size_t n = size_of(property.type);
        if(items > (bytes.size() - position) / n)
          throw_truncated(path, e, i);
        position += items * n;
      }
    }
    e.item_offsets.push_back(position - start);
    e.data.assign(in + start, in + position);
  }
  if(swapped)
    for(std::size_t i = 0; i < e.count; ++i)
      swap_item(e, i, true);
}

// The tokens of an ASCII body, one after another.
class Token_reader
{
public:
  Token_reader(const std::string& bytes, std::size_t position) : bytes_(bytes), position_(position) {}

  // The next token, or an empty view at the end.
  std::pair<const char*, const char*> next()
  {
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while(position_ < bytes_.size() && space(bytes_[position_]))
      ++position_;
    const std::size_t start = position_;
    while(position_ < bytes_.size() && !space(bytes_[position_]))
      ++position_;
    return {bytes_.data() + start, bytes_.data() + position_};
  }

  std::size_t remaining() const { return bytes_.size() - position_; }

private:
  const std::string& bytes_;
  std::size_t position_;
};

// Parses one ASCII value as `type`; false if the token is not a number of that type.
bool parse_value(std::pair<const char*, const char*> token, Ply_type type, double& value)
{
  const std::string_view text(token.first, std::size_t(token.second - token.first));
  if(is_real(type))
  {
    const double top = double((std::numeric_limits<float>::max)());
    return parse_real(text, value) &&
           (type == Ply_type::float64 || !std::isfinite(value) || std::abs(value) <= top);
  }
  long long integer = 0;
  if(!parse_integer(text, integer))
    return false;
  double low, high;
  integer_range(type, low, high);
  value = double(integer);
  return value >= low && value <= high;
}

void read_ascii_element(const std::string& path, Token_reader& tokens, Ply_element& e)
{
  const auto read = [&](std::size_t i, const Ply_property& property, Ply_type type, double& value) {
    const auto token = tokens.next();
    if(token.first == token.second)
      throw_truncated(path, e, i);
    if(!parse_value(token, type, value))
      throw File_error(path, "is malformed: PLY " + e.name + " item " + std::to_string(i) + " has '" +
                               std::string(token.first, std::min<std::size_t>(token.second - token.first, 40)) +
                               "' for its property '" + property.name + "'");
    const std::size_t at = e.data.size();
    e.data.resize(at + size_of(type));
    store(e.data.data() + at, type, value);
  };
  if(e.stride > 0)
    e.data.reserve(std::min(e.count * e.stride, tokens.remaining() * 8));
  else
    e.item_offsets.reserve(e.count + 1);
  for(std::size_t i = 0; i < e.count; ++i)
  {
    if(e.stride == 0)
      e.item_offsets.push_back(e.data.size());
    for(const Ply_property& property : e.properties)
    {
      double value = 1;
      if(property.is_list)
      {
        read(i, property, property.count_type, value);
        if(value < 0 || value > double(tokens.remaining()))
          throw File_error(path, "is malformed: PLY " + e.name + " item " + std::to_string(i) + " has a list of " +
                                   std::to_string(std::int64_t(value)) + " entries");
      }
      const std::size_t items = std::size_t(value);
      for(std::size_t k = 0; k < items; ++k)
        read(i, property, property.type, value);
    }
  }
  if(e.stride == 0)
    e.item_offsets.push_back(e.data.size());
}

// Finds the vertex and face elements and checks what the smoother reads from them.
void locate_mesh(const std::string& path, Ply_file& file)
{
  const auto element_named = [&](const char* name) {
    const auto it = std::find_if(file.elements.begin(), file.elements.end(),
                                 [&](const Ply_element& e) { return e.name == name; });
    return std::size_t(it - file.elements.begin());
  };
  file.vertex_element = element_named("vertex");
  if(file.vertex_element == file.elements.size())
    throw File_error(path, "has no PLY element 'vertex'");
  const Ply_element& vertices = file.elements[file.vertex_element];
  const char* const names[] = {"x", "y", "z"};
  for(int k = 0; k < 3; ++k)
  {
    file.coordinates[k] = vertices.find(names[k]);
    if(file.coordinates[k] == vertices.properties.size())
      throw File_error(path, std::string("has no vertex coordinate '") + names[k] + "'");
    const Ply_property& p = vertices.properties[file.coordinates[k]];
    if(p.is_list || !is_real(p.type))
      throw File_error(path, "has vertex coordinates of a type other than float or double");
  }
  file.face_element = element_named("face");
  if(file.face_element == file.elements.size())
    throw File_error(path, "contains no faces (no PLY element 'face')");
  const Ply_element& faces = file.elements[file.face_element];
  file.face_list = faces.find("vertex_indices");
  if(file.face_list == faces.properties.size())
    file.face_list = faces.find("vertex_index");
  if(file.face_list == faces.properties.size() || !faces.properties[file.face_list].is_list ||
     is_real(faces.properties[file.face_list].type))
    throw File_error(path, "has no PLY face property 'vertex_indices' that is a list of integers");
}

// Every face index names a vertex of the file.
void check_face_indices(const std::string& path, const Ply_file& file)
{
  const Ply_element& faces = file.elements[file.face_element];
  const Ply_type type = faces.properties[file.face_list].type;
  const double vertices = double(file.elements[file.vertex_element].count);
  for(std::size_t f = 0; f < faces.count; ++f)
  {
    const unsigned char* p = faces.data.data() + faces.offset(f, file.face_list);
    const Ply_type count_type = faces.properties[file.face_list].count_type;
    const std::size_t n = std::size_t(load(p, count_type));
    p += size_of(count_type);
    for(std::size_t k = 0; k < n; ++k, p += size_of(type))
    {
      const double v = load(p, type);
      if(v < 0 || v >= vertices)
        throw File_error(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(std::int64_t(v)) +
                                 " but there are only " + std::to_string(std::size_t(vertices)));
    }
  }
}

// ---------------------------------------------------------------- writing

// Appends the values of item `i` of `e` to `out` as one ASCII line.
void append_ascii_item(const Ply_element& e, std::size_t i, std::string& out)
{
  const unsigned char* p = e.data.data() + e.offset(i, 0);
  const auto put = [&](Ply_type type) {
    if(!out.empty() && out.back() != '\n')
      out += ' ';
    if(type == Ply_type::float32)
    {
      float v;
      std::memcpy(&v, p, 4);
      append_shortest(out, v);
    }
    else if(type == Ply_type::float64)
    {
      double v;
      std::memcpy(&v, p, 8);
      append_shortest(out, v);
    }
    else
      append_shortest(out, static_cast<long long>(load(p, type)));
    p += size_of(type);
  };
  for(const Ply_property& property : e.properties)
  {
    std::size_t items = 1;
    if(property.is_list)
    {
      items = std::size_t(load(p, property.count_type));
      put(property.count_type);
    }
    for(std::size_t k = 0; k < items; ++k)
      put(property.type);
  }
  out += '\n';
}

} // namespace

std::size_t Ply_element::offset(std::size_t i, std::size_t p) const
{
  if(stride > 0)
    return i * stride + (p < scalar_offsets.size() ? scalar_offsets[p] : 0);
  std::size_t at = item_offsets[i];
  for(std::size_t q = 0; q < p; ++q)
  {
    const Ply_property& property = properties[q];
    std::size_t items = 1;
    if(property.is_list)
    {
      items = std::size_t(load(data.data() + at, property.count_type));
      at += size_of(property.count_type);
    }
    at += items * size_of(property.type);
  }
  return at;
}

double Ply_element::value(std::size_t i, std::size_t p) const
{
  return load(data.data() + offset(i, p), properties[p].type);
}

void Ply_element::set_value(std::size_t i, std::size_t p, double x)
{
  store(data.data() + offset(i, p), properties[p].type, x);
}

std::size_t Ply_element::find(const std::string& name) const
{
  const auto it = std::find_if(properties.begin(), properties.end(),
                               [&](const Ply_property& p) { return p.name == name; });
  return std::size_t(it - properties.begin());
}

Ply_file read_ply_file(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  Header header = read_header(path, bytes);
  Ply_file& file = header.file;
  std::size_t position = header.body;
  Token_reader tokens(bytes, position);
  for(Ply_element& e : file.elements)
  {
    lay_out(e);
    if(file.encoding == Ply_encoding::ascii)
      read_ascii_element(path, tokens, e);
    else
      read_binary_element(path, bytes, position, e, is_swapped(file.encoding));
    lay_out_uniform_items(e);
  }
  locate_mesh(path, file);
  check_face_indices(path, file);
  return std::move(header.file);
}

bool write_ply_file(const Ply_file& file, Ply_encoding encoding, const std::string& path)
{
  Buffered_output out(path);
  if(!out.is_open())
    return false;
  std::string& text = out.buffer();
  text = "ply\nformat " + std::string(encoding_name(encoding)) + " 1.0\n";
  for(const std::string& line : file.header_lines)
    text += line + "\n";
  text += "end_header\n";
  const bool swapped = is_swapped(encoding);
  for(const Ply_element& e : file.elements)
  {
    if(encoding == Ply_encoding::ascii)
      for(std::size_t i = 0; i < e.count; ++i)
      {
        append_ascii_item(e, i, text);
        out.flush_when_full();
      }
    else if(!swapped)
      out.write(e.data.data(), e.data.size());
    else
    {
      Ply_element copy = e;
      for(std::size_t i = 0; i < copy.count; ++i)
        swap_item(copy, i, false);
      out.write(copy.data.data(), copy.data.size());
    }
  }
  return out.close();
}

std::vector<std::array<double, 3>> ply_positions(const Ply_file& file)
{
  const Ply_element& vertices = file.elements[file.vertex_element];
  std::vector<std::array<double, 3>> positions(vertices.count);
  for(std::size_t v = 0; v < vertices.count; ++v)
    for(int k = 0; k < 3; ++k)
      positions[v][k] = vertices.value(v, file.coordinates[k]);
  return positions;
}

Face_list ply_faces(const Ply_file& file)
{
  const Ply_element& faces = file.elements[file.face_element];
  const Ply_property& list = faces.properties[file.face_list];
  Face_list polygons;
  polygons.reserve_corners(faces.data.size() / size_of(list.type)); // at least the corners, at most the file's bytes
  std::vector<std::size_t> polygon;
  for(std::size_t f = 0; f < faces.count; ++f)
  {
    const unsigned char* p = faces.data.data() + faces.offset(f, file.face_list);
    polygon.resize(std::size_t(load(p, list.count_type)));
    p += size_of(list.count_type);
    for(std::size_t& v : polygon)
    {
      v = std::size_t(load(p, list.type));
      p += size_of(list.type);
    }
    polygons.push_back(polygon);
  }
  return polygons;
}

Ply_file make_ply_file(const std::vector<std::array<double, 3>>& positions,
                       const Face_list& faces)
{
  Ply_file file;
  file.encoding = Ply_encoding::binary_little_endian;
  file.header_lines = {"element vertex " + std::to_string(positions.size()), "property double x",
                       "property double y", "property double z", "element face " + std::to_string(faces.size()),
                       "property list uchar int vertex_indices"};
  Ply_element vertices{"vertex", positions.size(), {}, {}, 0, {}, {}};
  for(const char* name : {"x", "y", "z"})
    vertices.properties.push_back({name, Ply_type::float64, false, Ply_type::uint8});
  lay_out(vertices);
  vertices.data.resize(positions.size() * vertices.stride);
  for(std::size_t v = 0; v < positions.size(); ++v)
    for(int k = 0; k < 3; ++k)
      vertices.set_value(v, std::size_t(k), positions[v][k]);
  Ply_element polygons{"face", faces.size(), {{"vertex_indices", Ply_type::int32, true, Ply_type::uint8}}, {}, 0, {}, {}};
  for(const auto& face : faces)
  {
    polygons.item_offsets.push_back(polygons.data.size());
    polygons.data.resize(polygons.data.size() + 1 + 4 * face.size());
    unsigned char* p = polygons.data.data() + polygons.item_offsets.back();
    store(p++, Ply_type::uint8, double(face.size()));
    for(std::size_t v : face)
    {
      store(p, Ply_type::int32, double(v));
      p += 4;
    }
  }
  polygons.item_offsets.push_back(polygons.data.size());
  file.elements = {std::move(vertices), std::move(polygons)};
  file.vertex_element = 0;
  file.face_element = 1;
  file.face_list = 0;
  file.coordinates = {{0, 1, 2}};
  return file;
}

namespace {

// The positions of the vertex element's nx, ny and nz; false unless all three are real scalars.
bool normal_properties(const Ply_file& file, std::size_t (&n)[3])
{
  const Ply_element& vertices = file.elements[file.vertex_element];
  const char* names[3] = {"nx", "ny", "nz"};
  for(int k = 0; k < 3; ++k)
  {
    n[k] = vertices.find(names[k]);
    if(n[k] >= vertices.properties.size() || vertices.properties[n[k]].is_list ||
       !is_real(vertices.properties[n[k]].type))
      return false;
  }
  return true;
}

} // namespace

bool has_ply_vertex_normals(const Ply_file& file)
{
  std::size_t n[3];
  return normal_properties(file, n);
}

void set_ply_vertices(Ply_file& file, const std::vector<std::array<double, 3>>& positions,
                      const std::vector<std::array<double, 3>>& normals)
{
  Ply_element& vertices = file.elements[file.vertex_element];
  for(std::size_t v = 0; v < vertices.count; ++v)
    for(int k = 0; k < 3; ++k)
      vertices.set_value(v, file.coordinates[k], positions[v][k]);
  std::size_t n[3];
  if(normals.empty() || !normal_properties(file, n))
    return;
  for(std::size_t v = 0; v < vertices.count; ++v)
    for(int k = 0; k < 3; ++k)
      vertices.set_value(v, n[k], normals[v][k]);
}

void set_ply_faces(Ply_file& file, const Face_list& faces,
                   const std::vector<std::size_t>& source_face)
{
  const Ply_element& old = file.elements[file.face_element];
  Ply_element e{old.name, faces.size(), old.properties, {}, 0, {}, {}};
  const Ply_property& list = old.properties[file.face_list];
  for(std::size_t k = 0; k < faces.size(); ++k)
  {
    e.item_offsets.push_back(e.data.size());
    const std::size_t source = source_face[k];
    for(std::size_t p = 0; p < old.properties.size(); ++p)
    {
      if(p != file.face_list)
      {
        const std::size_t first = old.offset(source, p);
        const std::size_t last = p + 1 < old.properties.size() ? old.offset(source, p + 1) : old.offset(source + 1, 0);
        e.data.insert(e.data.end(), old.data.begin() + std::ptrdiff_t(first), old.data.begin() + std::ptrdiff_t(last));
        continue;
      }
      const std::size_t at = e.data.size();
      e.data.resize(at + size_of(list.count_type) + faces[k].size() * size_of(list.type));
      unsigned char* q = e.data.data() + at;
      store(q, list.count_type, double(faces[k].size()));
      q += size_of(list.count_type);
      for(std::size_t v : faces[k])
      {
        store(q, list.type, double(v));
        q += size_of(list.type);
      }
    }
  }
  e.item_offsets.push_back(e.data.size());
  std::size_t element = 0;
  for(std::string& line : file.header_lines)
  {
    std::istringstream words(line);
    std::string keyword;
    if(words >> keyword && keyword == "element" && element++ == file.face_element)
      line = "element " + old.name + " " + std::to_string(faces.size());
  }
  file.elements[file.face_element] = std::move(e);
}

bool has_ply_attributes(const Ply_file& file)
{
  std::size_t properties = 0;
  for(const Ply_element& e : file.elements)
    properties += e.properties.size();
  return file.elements.size() > 2 || properties > 4;
}

} // namespace fpsmooth
