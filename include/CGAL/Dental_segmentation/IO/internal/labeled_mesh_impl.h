// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_IO_INTERNAL_LABELED_MESH_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_IO_INTERNAL_LABELED_MESH_IMPL_H

// Implementation of IO/labeled_mesh.h (non-template functions).

#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/PLY/PLY_reader.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace CGAL {
namespace Dental_segmentation {
namespace IO {
namespace internal {

inline std::string lower_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  const std::size_t slash = filename.find_last_of("/\\");
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = filename.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

template <typename T>
bool assign_integer_property(CGAL::IO::internal::PLY_element& element, const char* tag, long long& out)
{
  if(!element.has_property<T>(tag))
    return false;
  T value{};
  element.assign(value, tag);
  out = static_cast<long long>(value);
  return true;
}

inline bool read_integer_property(CGAL::IO::internal::PLY_element& element, const char* tag, long long& out)
{
  return assign_integer_property<boost::int32_t>(element, tag, out) ||
         assign_integer_property<boost::uint32_t>(element, tag, out) ||
         assign_integer_property<boost::int16_t>(element, tag, out) ||
         assign_integer_property<boost::uint16_t>(element, tag, out) ||
         assign_integer_property<boost::int8_t>(element, tag, out) ||
         assign_integer_property<boost::uint8_t>(element, tag, out);
}

template <typename T>
bool read_index_list_as(CGAL::IO::internal::PLY_element& element, const char* tag,
                        std::vector<long long>& out)
{
  if(!element.has_property(tag, std::vector<T>()))
    return false;
  std::vector<T> values;
  element.assign(values, tag);
  out.assign(values.begin(), values.end());
  return true;
}

inline bool read_index_list(CGAL::IO::internal::PLY_element& element, std::vector<long long>& out)
{
  for(const char* tag : {"vertex_indices", "vertex_index"})
    if(read_index_list_as<boost::int32_t>(element, tag, out) ||
       read_index_list_as<boost::uint32_t>(element, tag, out) ||
       read_index_list_as<boost::int16_t>(element, tag, out) ||
       read_index_list_as<boost::uint16_t>(element, tag, out) ||
       read_index_list_as<boost::int8_t>(element, tag, out) ||
       read_index_list_as<boost::uint8_t>(element, tag, out))
      return true;
  return false;
}

// the most vertices a face (a PLY list, an OFF face) may declare: only triangles are read, and
// CGAL's readers allocate whatever a corrupt count says before reading the values
constexpr long long maximum_face_size = 1000;

// whether `s` is a non-empty string of decimal digits that fits an unsigned 64-bit count
inline bool is_count(const std::string& s)
{
  return !s.empty() && s.size() <= 19 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// the format that the first bytes of a file of `size` bytes show ("ply", "off", "stl"), or "" when
// they show none (OBJ has no signature)
inline std::string format_from_content(std::istream& is, std::streamoff size)
{
  char head[84] = {0};
  is.read(head, sizeof(head));
  const std::streamsize got = is.gcount();
  is.clear();
  is.seekg(0, std::ios::beg);
  const std::string text(head, static_cast<std::size_t>(got));
  auto starts = [&text](const char* word) {
    const std::size_t n = std::strlen(word);
    return text.size() > n && text.compare(0, n, word) == 0 &&
           std::isspace(static_cast<unsigned char>(text[n])) != 0;
  };
  if(starts("ply"))
    return "ply";
  if(starts("OFF") || starts("COFF") || starts("NOFF") || starts("CNOFF"))
    return "off";
  if(got == 84)
  {
    std::uint32_t count = 0; // a binary STL: an 80-byte header, a count, 50 bytes per triangle
    std::memcpy(&count, head + 80, 4);
    if(84 + 50 * static_cast<unsigned long long>(count) == static_cast<unsigned long long>(size))
      return "stl";
  }
  if(starts("solid"))
    return "stl";
  return "";
}

// the bytes one value of a PLY scalar type takes in a binary file, 0 for an unknown type
inline std::size_t PLY_type_size(const std::string& type)
{
  static const std::pair<const char*, std::size_t> types[] = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  for(const auto& t : types)
    if(type == t.first)
      return t.second;
  return 0;
}

// What the reading loop needs to know of a PLY header: the encoding and, per element and property,
// the size in bytes of a list's count (0 for a scalar property) and whether the count is signed.
struct PLY_layout
{
  bool ascii = false;
  bool big_endian = false;
  std::vector<std::vector<std::pair<std::size_t, bool> > > lists;
  // for the bulk reader of binary files: per element its name and count, per property its name,
  // its type (for a list: its items' type) and for a list its count's type
  struct Property
  {
    std::string name, type, count_type;
  };
  struct Element
  {
    std::string name;
    unsigned long long count = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  std::size_t header_bytes = 0;
  std::vector<std::string> comments; // the header's comment lines, without "comment "
};

// Checks a PLY header before CGAL's reader sees it (which trusts it: a property before any
// element crashes it, and an absurd element count makes it allocate without bound): the magic
// word, one known format, every property inside an element and of a known type, and element
// counts that the file's size can hold. Leaves `is` at the start of the file.
inline PLY_layout check_PLY_header(const std::string& filename, std::istream& is, std::streamoff file_size)
{
  PLY_layout layout;
  auto fail = [&](const std::string& why) {
    throw Input_error(filename + ": not a valid PLY file (" + why + ")");
  };
  std::string line;
  bool magic = false, ended = false, has_format = false;
  struct Element
  {
    std::string name;
    unsigned long long count = 0;
    std::size_t min_bytes = 0; // the fewest bytes one item can take in the file
  };
  std::vector<Element> elements;
  std::size_t header_bytes = 0;
  while(!ended && header_bytes < (1u << 20) && std::getline(is, line))
  {
    header_bytes += line.size() + 1;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(!magic)
    {
      if(keyword != "ply")
        fail("it does not start with 'ply'");
      magic = true;
      continue;
    }
    if(keyword == "format")
    {
      std::string format;
      words >> format;
      if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail("unknown format '" + format + "'");
      layout.ascii = format == "ascii";
      layout.big_endian = format == "binary_big_endian";
      has_format = true;
    }
    else if(keyword == "element")
    {
      Element e;
      std::string count;
      words >> e.name >> count;
      if(!is_count(count))
        fail("element '" + e.name + "' has no valid count");
      e.count = std::stoull(count);
      elements.push_back(e);
      layout.lists.emplace_back();
      layout.elements.push_back({e.name, e.count, {}});
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        fail("a property comes before any element");
      std::string type;
      words >> type;
      std::size_t bytes = 0;
      if(type == "list")
      {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        bytes = PLY_type_size(count_type);
        if(bytes == 0 || PLY_type_size(item_type) == 0)
          fail("a list property has an unknown type '" + count_type + " " + item_type + "'");
        if(count_type.find("float") != std::string::npos || count_type == "double")
          fail("a list's count has a floating-point type '" + count_type + "'");
        const bool is_signed = count_type == "char" || count_type == "int8" || count_type == "short" ||
                               count_type == "int16" || count_type == "int" || count_type == "int32";
        layout.lists.back().push_back({bytes, is_signed});
        std::string name;
        words >> name;
        layout.elements.back().properties.push_back({name, item_type, count_type});
      }
      else if((bytes = PLY_type_size(type)) == 0)
        fail("a property has an unknown type '" + type + "'");
      else
      {
        layout.lists.back().push_back({0, false});
        std::string name;
        words >> name;
        layout.elements.back().properties.push_back({name, type, ""});
      }
      elements.back().min_bytes += layout.ascii ? 2 : bytes; // ASCII: at least one digit and a separator
    }
    else if(keyword == "end_header")
      ended = true;
    else if(keyword == "comment")
    {
      const std::string text = line.size() > 8 ? line.substr(8) : std::string();
      if(!text.empty())
        layout.comments.push_back(text);
    }
    else if(keyword != "comment" && keyword != "obj_info" && !keyword.empty())
      fail("unknown header line '" + line.substr(0, 40) + "'");
  }
  if(!ended)
    fail("no 'end_header'");
  layout.header_bytes = header_bytes;
  if(!has_format)
    fail("no 'format' line");
  const unsigned long long body = static_cast<unsigned long long>(std::max<std::streamoff>(0, file_size - static_cast<std::streamoff>(header_bytes)));
  unsigned long long needed = 0;
  for(const Element& e : elements)
  {
    const unsigned long long per_item = std::max<std::size_t>(e.min_bytes, 1);
    if(e.count > body / per_item || needed + e.count * per_item > body + 1)
      throw Input_error(filename + ": the PLY file is truncated or corrupt (its header declares " +
                        std::to_string(e.count) + " '" + e.name + "' items, which do not fit in its " +
                        std::to_string(body) + " bytes of data)");
    needed += e.count * per_item;
  }
  is.clear();
  is.seekg(0, std::ios::beg);
  return layout;
}

// The count of the list that `is` is at, read ahead and put back (CGAL's reader allocates what a
// list's count says: 2^32 - 1 values for a corrupt face).
inline long long peek_list_count(std::istream& is, const PLY_layout& layout, std::size_t bytes, bool is_signed)
{
  const std::streampos at = is.tellg();
  long long count = -1;
  if(layout.ascii)
  {
    std::string token;
    is >> token;
    try
    {
      std::size_t used = 0;
      count = std::stoll(token, &used);
      if(used != token.size())
        count = -1;
    }
    catch(const std::exception&)
    {
      count = -1;
    }
  }
  else
  {
    unsigned char b[4] = {0, 0, 0, 0};
    is.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(bytes));
    unsigned long long u = 0;
    for(std::size_t k = 0; k < bytes; ++k)
      u |= static_cast<unsigned long long>(b[layout.big_endian ? bytes - 1 - k : k]) << (8 * k);
    count = static_cast<long long>(u);
    if(is_signed && bytes < 8 && (u >> (8 * bytes - 1)) != 0)
      count -= static_cast<long long>(1ull << (8 * bytes));
  }
  is.clear();
  is.seekg(at);
  return count;
}

// Checks the counts of an OFF header against the file's size before CGAL's reader sees them (it
// allocates what they declare: 2^31 vertices in a 2 kB file took 16 GB). Leaves `is` at the start.
inline void check_OFF_header(const std::string& filename, std::istream& is, std::streamoff file_size)
{
  // one pass over the lines: the header's 4 tokens (keyword and counts, comments skipped), then one
  // vertex and one face per line, as OFF writers do
  std::string line, word;
  std::vector<std::string> header;
  unsigned long long count[2] = {0, 0}, vertex_lines = 0, face = 0;
  bool counted = false;
  while(std::getline(is, line))
  {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    if(header.size() < 4)
    {
      while(header.size() < 4 && words >> word)
        header.push_back(word);
      if(header.size() < 4)
        continue;
      // binary OFF and the nOFF / 4OFF variants, whose header has more tokens, are left to CGAL
      if(header[1] == "BINARY" || header[0].find("OFF") == std::string::npos ||
         header[0].find_first_of("n4") != std::string::npos || !is_count(header[1]) || !is_count(header[2]))
        break;
      count[0] = std::stoull(header[1]);
      count[1] = std::stoull(header[2]);
      // at least "0 0 0\n" per vertex and "3 0 1 2\n" per face
      const unsigned long long size = static_cast<unsigned long long>(file_size);
      if(count[0] > size / 6 || count[1] > size / 8 || 6 * count[0] + 8 * count[1] > size)
        throw Input_error(filename + ": the OFF file is truncated or corrupt (its header declares " +
                          std::to_string(count[0]) + " vertices and " + std::to_string(count[1]) +
                          " faces, which do not fit in its " + std::to_string(file_size) + " bytes)");
      counted = true;
      continue; // a header line holds no vertex
    }
    if(!counted || face >= count[1])
      break;
    std::string first;
    if(!(words >> first))
      continue;
    if(vertex_lines < count[0])
    {
      ++vertex_lines;
      continue;
    }
    // each face's vertex count (CGAL's reader allocates what it says: 2^32 - 1 for a corrupt face)
    if(first.size() > 6 || !is_count(first) || std::stoll(first) > maximum_face_size)
      throw Input_error(filename + ": the OFF file is corrupt (face " + std::to_string(face) + " has '" +
                        first.substr(0, 20) + "' vertices; a face has 3 to 1000 vertices)");
    ++face;
  }
  is.clear();
  is.seekg(0, std::ios::beg);
}

// A binary PLY's body read at once and decoded in place: the common case of a scan (one vertex
// element with float or double x, y, z, one face element with a list of vertex indices and maybe an
// integer label before or after it, any other scalar properties and elements without lists). Returns false, having
// read nothing, for any other layout; throws Input_error for a truncated body or a face that is
// not a triangle, as the generic reader does.
inline bool read_binary_PLY_bulk(const std::string& filename, std::istream& is, const PLY_layout& layout,
                                 Triangle_soup& soup)
{
  if(layout.ascii)
    return false;
  struct Field
  {
    std::size_t offset = 0, size = 0; // scalars: where in the item, and how many bytes
    char kind = 'i';                  // 'f' floating point, 'i' signed, 'u' unsigned
  };
  auto field_of = [](const std::string& type) {
    Field f;
    f.size = PLY_type_size(type);
    f.kind = type.find("float") != std::string::npos || type == "double" ? 'f'
             : type[0] == 'u' ? 'u' : 'i';
    return f;
  };
  // the elements: each a fixed-size item, except the face element's one list (its indices)
  std::size_t vertex_element = layout.elements.size(), face_element = layout.elements.size();
  for(std::size_t e = 0; e < layout.elements.size(); ++e)
  {
    const std::string& n = layout.elements[e].name;
    if((n == "vertex" || n == "vertices") && vertex_element == layout.elements.size())
      vertex_element = e;
    else if((n == "face" || n == "faces") && face_element == layout.elements.size())
      face_element = e;
  }
  if(vertex_element == layout.elements.size() || face_element == layout.elements.size())
    return false;
  Field xyz[3], label, count, index;
  bool has[3] = {false, false, false}, has_label = false, has_list = false, label_after_list = false;
  std::size_t before_list = 0, after_list = 0; // face item bytes before and after the list
  std::vector<std::size_t> item_bytes(layout.elements.size(), 0);
  for(std::size_t e = 0; e < layout.elements.size(); ++e)
    for(const PLY_layout::Property& p : layout.elements[e].properties)
    {
      if(!p.count_type.empty())
      {
        if(e != face_element || has_list || (p.name != "vertex_indices" && p.name != "vertex_index"))
          return false;
        has_list = true;
        count = field_of(p.count_type);
        index = field_of(p.type);
        if(index.kind == 'f')
          return false;
        continue;
      }
      Field f = field_of(p.type);
      std::size_t& at = e == face_element ? (has_list ? after_list : before_list) : item_bytes[e];
      f.offset = at;
      at += f.size;
      if(e == vertex_element)
        for(int k = 0; k < 3; ++k)
          if(p.name == std::string(1, char('x' + k)))
          {
            if(f.kind != 'f')
              return false;
            xyz[k] = f;
            has[k] = true;
          }
      if(e == face_element && p.name == "label")
      {
        if(f.kind == 'f')
          return false;
        label = f;
        has_label = true;
        label_after_list = has_list;
      }
    }
  if(!has[0] || !has[1] || !has[2] || !has_list)
    return false;
  // the body at once
  is.clear();
  is.seekg(0, std::ios::end);
  const std::streamoff size = is.tellg();
  const std::streamoff body_size = size - std::streamoff(layout.header_bytes);
  if(body_size < 0)
    return false;
  std::vector<unsigned char> body(static_cast<std::size_t>(body_size));
  is.seekg(std::streamoff(layout.header_bytes), std::ios::beg);
  is.read(reinterpret_cast<char*>(body.data()), body_size);
  if(is.gcount() != body_size)
    return false;
  const bool swap = layout.big_endian != [] {
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    return first != 1;
  }();
  auto truncated = [&](const std::string& element, unsigned long long item, unsigned long long count_) {
    return Input_error(filename + ": the PLY file is truncated or corrupt (element '" + element + "', item " +
                       std::to_string(item) + " of " + std::to_string(count_) + ")");
  };
  auto as_double = [&](const unsigned char* at, const Field& f) {
    unsigned char c[8];
    std::memcpy(c, at + f.offset, f.size);
    if(swap)
      std::reverse(c, c + f.size);
    if(f.size == 4)
    {
      float x;
      std::memcpy(&x, c, 4);
      return double(x);
    }
    double x;
    std::memcpy(&x, c, 8);
    return x;
  };
  auto as_integer = [&](const unsigned char* at, const Field& f) {
    unsigned char c[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::memcpy(c, at + f.offset, f.size);
    if(swap)
      std::reverse(c, c + f.size);
    unsigned long long u = 0;
    for(std::size_t k = 0; k < f.size; ++k)
      u |= static_cast<unsigned long long>(c[k]) << (8 * k);
    long long v = static_cast<long long>(u);
    if(f.kind == 'i' && f.size < 8 && (u >> (8 * f.size - 1)) != 0)
      v -= static_cast<long long>(1ull << (8 * f.size));
    return v;
  };
  std::size_t at = 0;
  for(std::size_t e = 0; e < layout.elements.size(); ++e)
  {
    const PLY_layout::Element& el = layout.elements[e];
    if(e != face_element)
    {
      if(item_bytes[e] * el.count > body.size() - at)
        throw truncated(el.name, (body.size() - at) / std::max<std::size_t>(1, item_bytes[e]), el.count);
      if(e == vertex_element)
      {
        soup.points.resize(el.count);
        for(unsigned long long j = 0; j < el.count; ++j, at += item_bytes[e])
          for(int k = 0; k < 3; ++k)
            soup.points[j][k] = as_double(body.data() + at, xyz[k]);
      }
      else
        at += item_bytes[e] * el.count;
      continue;
    }
    soup.triangles.resize(el.count);
    if(has_label)
      soup.face_labels.resize(el.count);
    for(unsigned long long j = 0; j < el.count; ++j)
    {
      if(before_list + count.size > body.size() - at)
        throw truncated(el.name, j, el.count);
      if(has_label && !label_after_list)
        soup.face_labels[j] = static_cast<int>(as_integer(body.data() + at, label));
      at += before_list;
      const long long n = as_integer(body.data() + at, count);
      at += count.size;
      if(n < 0 || n > maximum_face_size)
        throw Input_error(filename + ": the PLY file is corrupt (element '" + el.name + "', item " +
                          std::to_string(j) + ": a list of " + std::to_string(n) +
                          " values; a face has 3 to 1000 vertices)");
      if(std::size_t(n) * index.size > body.size() - at)
        throw truncated(el.name, j, el.count);
      if(n != 3)
      {
        // a face that is not a triangle: the general reader (read_PLY_soup) splits it
        soup = Triangle_soup();
        return false;
      }
      for(std::size_t k = 0; k < 3; ++k, at += index.size)
      {
        const long long v = as_integer(body.data() + at, index);
        if(v < 0)
          throw Input_error(filename + ": face " + std::to_string(j) + " has a negative vertex index");
        soup.triangles[j][k] = static_cast<std::size_t>(v);
      }
      if(after_list > body.size() - at)
        throw truncated(el.name, j, el.count);
      if(has_label && label_after_list)
        soup.face_labels[j] = static_cast<int>(as_integer(body.data() + at, label));
      at += after_list;
    }
  }
  return true;
}

inline void read_PLY_soup(const std::string& filename, std::istream& is, const PLY_layout& layout, Triangle_soup& soup)
{
  if(read_binary_PLY_bulk(filename, is, layout, soup))
  {
    soup.comments = layout.comments;
    return;
  }
  is.clear();
  is.seekg(0, std::ios::beg);
  CGAL::IO::internal::PLY_reader reader(false);
  if(!reader.init(is))
    throw Input_error(filename + ": not a valid PLY file (bad or incomplete header)");
  {
    std::istringstream comments(reader.comments());
    std::string line;
    while(std::getline(comments, line))
      if(!line.empty())
        soup.comments.push_back(line);
  }
  bool has_vertex_element = false, has_face_element = false;
  for(std::size_t e = 0; e < reader.number_of_elements(); ++e)
  {
    CGAL::IO::internal::PLY_element& element = reader.element(e);
    const bool is_vertex = element.name() == "vertex" || element.name() == "vertices";
    const bool is_face = element.name() == "face" || element.name() == "faces";
    if(is_vertex)
    {
      has_vertex_element = true;
      if(!element.has_property("x", double()) || !element.has_property("y", double()) ||
         !element.has_property("z", double()))
        throw Input_error(filename + ": the PLY vertices have no float or double x, y, z");
      soup.points.reserve(element.number_of_items());
    }
    bool face_labels = false;
    if(is_face)
    {
      has_face_element = true;
      soup.polygons.reserve(element.number_of_items());
      long long dummy = 0;
      face_labels = read_integer_property(element, "label", dummy);
      if(!face_labels)
        for(std::size_t k = 0; k < element.number_of_properties(); ++k)
          if(element.property(k)->name() == "label")
            throw Input_error(filename + ": the PLY face property 'label' is not an integer");
      if(face_labels)
        soup.face_labels.reserve(element.number_of_items());
    }
    std::vector<long long> indices;
    for(std::size_t j = 0; j < element.number_of_items(); ++j)
    {
      for(std::size_t k = 0; k < element.number_of_properties(); ++k)
      {
        const std::pair<std::size_t, bool> list =
            e < layout.lists.size() && k < layout.lists[e].size() ? layout.lists[e][k] : std::make_pair(std::size_t(0), false);
        if(list.first > 0)
        {
          const long long count = peek_list_count(is, layout, list.first, list.second);
          if(count < 0 || count > maximum_face_size)
            throw Input_error(filename + ": the PLY file is corrupt (element '" + element.name() + "', item " +
                              std::to_string(j) + ": a list of " + std::to_string(count) +
                              " values; a face has 3 to 1000 vertices)");
        }
        element.property(k)->get(is);
        if(is.fail())
          throw Input_error(filename + ": the PLY file is truncated or corrupt (element '" +
                            element.name() + "', item " + std::to_string(j) + " of " +
                            std::to_string(element.number_of_items()) + ")");
      }
      if(is_vertex)
      {
        std::array<double, 3> p{{0, 0, 0}};
        element.assign(p[0], "x");
        element.assign(p[1], "y");
        element.assign(p[2], "z");
        soup.points.push_back(p);
      }
      else if(is_face)
      {
        if(!read_index_list(element, indices))
          throw Input_error(filename + ": the PLY faces have no 'vertex_indices' list");
        std::vector<std::size_t> face(indices.size());
        for(std::size_t k = 0; k < indices.size(); ++k)
        {
          if(indices[k] < 0)
            throw Input_error(filename + ": face " + std::to_string(j) + " has a negative vertex index");
          face[k] = static_cast<std::size_t>(indices[k]);
        }
        soup.polygons.push_back(std::move(face));
        if(face_labels)
        {
          long long label = 0;
          read_integer_property(element, "label", label);
          soup.face_labels.push_back(static_cast<int>(label));
        }
      }
    }
  }
  if(!has_vertex_element || !has_face_element)
    throw Input_error(filename + ": the PLY file has no " +
                      std::string(has_vertex_element ? "face" : "vertex") + " element");
}

inline void read_generic_soup(const std::string& filename, Triangle_soup& soup)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool ok = false;
  try
  {
    ok = CGAL::IO::read_polygon_soup(filename, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const std::exception& e)
  {
    throw Input_error(filename + ": cannot be parsed (" + e.what() + ")");
  }
  if(!ok)
    throw Input_error(filename + ": cannot be parsed as " + lower_extension(filename) +
                      " (corrupt, truncated or not of that format)");
  soup.points.reserve(points.size());
  for(const Point& p : points)
    soup.points.push_back({{p.x(), p.y(), p.z()}});
  soup.polygons = std::move(polygons);
}

// the faces read as polygons (soup.polygons, with a label each when the file has labels) made
// triangles: a triangle as it is, a larger face split by PMP::triangulate_faces() on its own (a
// fan when that fails: a degenerate face), its triangles in its place and sharing its label;
// soup.polygons is kept only when some face was split. The indices must be valid.
inline void triangulate_file_faces(const std::string& filename, Triangle_soup& soup)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Polygon_mesh;
  std::vector<int> labels;
  labels.swap(soup.face_labels);
  soup.triangles.clear();
  soup.triangles.reserve(soup.polygons.size());
  soup.triangle_polygon.clear();
  soup.triangulated_faces = 0;
  Polygon_mesh m;
  std::vector<Polygon_mesh::Vertex_index> vs;
  for(std::size_t j = 0; j < soup.polygons.size(); ++j)
  {
    const std::vector<std::size_t>& f = soup.polygons[j];
    if(f.size() < 3)
      throw Input_error(filename + ": face " + std::to_string(j) + " has " + std::to_string(f.size()) +
                        " vertices; a face needs at least three");
    const std::size_t first = soup.triangles.size();
    bool split = false;
    if(f.size() > 3)
    {
      ++soup.triangulated_faces;
      // CGAL's triangulation (a constrained Delaunay triangulation in the face's plane) needs a
      // face of distinct points with a normal: a repeated vertex or position (found by the fuzzer:
      // it crashed) or a face with no area gets a fan, whose degenerate triangles the repair
      // leaves out
      bool usable = true;
      double normal[3] = {0, 0, 0};
      std::set<std::array<double, 3> > at;
      for(std::size_t k = 0; k < f.size(); ++k)
      {
        const auto& a = soup.points[f[k]];
        const auto& b = soup.points[f[(k + 1) % f.size()]];
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]); // Newell's normal
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
        usable = usable && at.insert(a).second;
      }
      usable = usable && normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2] > 0;
      // the face alone as a mesh (its vertex k is the face's k-th point), triangulated by CGAL
      m.clear();
      vs.clear();
      for(std::size_t v : f)
        vs.push_back(m.add_vertex(Point(soup.points[v][0], soup.points[v][1], soup.points[v][2])));
      const Polygon_mesh::Face_index face = usable ? m.add_face(vs) : Polygon_mesh::null_face();
      if(face != Polygon_mesh::null_face() && CGAL::Polygon_mesh_processing::triangulate_faces(m))
      {
        split = true;
        for(Polygon_mesh::Face_index t : m.faces())
        {
          std::array<std::size_t, 3> tri{{0, 0, 0}};
          std::size_t k = 0;
          for(Polygon_mesh::Vertex_index v : vertices_around_face(m.halfedge(t), m))
            if(k < 3)
              tri[k++] = f[std::size_t(v)];
          split = split && k == 3;
          soup.triangles.push_back(tri);
        }
      }
      if(!split) // a fan, whatever the face's shape
      {
        soup.triangles.resize(first);
        for(std::size_t k = 1; k + 1 < f.size(); ++k)
          soup.triangles.push_back({{f[0], f[k], f[k + 1]}});
      }
    }
    else
      soup.triangles.push_back({{f[0], f[1], f[2]}});
    for(std::size_t t = first; t < soup.triangles.size(); ++t)
    {
      soup.triangle_polygon.push_back(j);
      if(!labels.empty())
        soup.face_labels.push_back(labels[j]);
    }
  }
  if(soup.triangulated_faces == 0)
  {
    soup.polygons.clear();
    soup.polygons.shrink_to_fit();
    soup.triangle_polygon.clear();
  }
}

struct Counting_orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Repair_report* report;
  explicit Counting_orientation_visitor(Repair_report* r) : report(r) {}
  void non_manifold_edge(std::size_t, std::size_t, std::size_t) { ++report->non_manifold_edges; }
  void non_manifold_vertex(std::size_t, std::size_t) { ++report->non_manifold_vertices; }
  void duplicated_vertex(std::size_t, std::size_t) { ++report->duplicated_points; }
  void polygon_orientation_reversed(std::size_t) { ++report->reoriented_faces; }
};

// writes values little-endian at `at`, which it advances (the room must be there)
struct Little_endian_writer
{
  char* at;
  void bytes(const unsigned char* b, std::size_t n)
  {
    std::memcpy(at, b, n);
    at += n;
  }
  template <typename T>
  void put(T value)
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    if(first != 1) // big-endian host
      std::reverse(b, b + sizeof(T));
    bytes(b, sizeof(T));
  }
};

// what PMP's soup orientation did on a part of a soup (in that part's indices); PMP copies its
// visitor, so the record is kept apart
struct Local_orientation_record
{
  std::size_t non_manifold_edges = 0;
  std::vector<std::size_t> non_manifold_vertices;
  std::vector<std::pair<std::size_t, std::size_t> > duplicated; // (old, new)
};
struct Local_orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Local_orientation_record* record;
  explicit Local_orientation_visitor(Local_orientation_record* r) : record(r) {}
  void non_manifold_edge(std::size_t, std::size_t, std::size_t) { ++record->non_manifold_edges; }
  void non_manifold_vertex(std::size_t v, std::size_t) { record->non_manifold_vertices.push_back(v); }
  void duplicated_vertex(std::size_t v, std::size_t w) { record->duplicated.push_back({v, w}); }
};

// Orients and makes 2-manifold only the part of a soup around its non-manifold points `bad`, with
// CGAL PMP's orient_polygon_soup() on the triangles within two rings of them: the rest of a scan
// is already an oriented 2-manifold (the common case: a few bad spots in a clean scan), and PMP on
// the whole soup takes most of the time of reading it. Points of that part that PMP duplicates are
// kept only when all their triangles are in the part (elsewhere PMP saw only some of their fans);
// each connected piece of the part keeps the orientation that most of its edges with the rest
// agree with. Returns false, leaving the soup as it was, when the result is still not an oriented
// 2-manifold (then PMP must see the whole soup).
inline bool orient_around(std::vector<std::array<double, 3> >& points, std::vector<std::array<std::size_t, 3> >& polygons,
                          const std::vector<std::size_t>& bad, Repair_report& report)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  const std::size_t n = points.size(), m = polygons.size();
  const std::vector<std::size_t> first = corner_offsets(n, polygons);
  std::vector<std::size_t> fill(first.begin(), first.end() - 1), star(3 * m);
  for(std::size_t f = 0; f < m; ++f)
    for(std::size_t v : polygons[f])
      star[fill[v]++] = f;
  // the part: the triangles around the bad points, and two rings more
  std::vector<char> in_part(m, 0), seen(n, 0);
  std::vector<std::size_t> frontier = bad, part;
  for(std::size_t v : bad)
    seen[v] = 1;
  for(int ring = 0; ring < 3; ++ring)
  {
    std::vector<std::size_t> next;
    for(std::size_t v : frontier)
      for(std::size_t c = first[v]; c < first[v + 1]; ++c)
        if(!in_part[star[c]])
        {
          in_part[star[c]] = 1;
          part.push_back(star[c]);
          for(std::size_t w : polygons[star[c]])
            if(!seen[w])
            {
              seen[w] = 1;
              next.push_back(w);
            }
        }
    frontier.swap(next);
  }
  std::sort(part.begin(), part.end());
  // the part as a soup of its own
  std::vector<std::size_t> local(n, std::size_t(-1)), global;
  std::vector<Point> part_points;
  std::vector<std::vector<std::size_t> > part_polygons;
  for(std::size_t f : part)
  {
    std::vector<std::size_t> t;
    for(std::size_t v : polygons[f])
    {
      if(local[v] == std::size_t(-1))
      {
        local[v] = global.size();
        global.push_back(v);
        part_points.emplace_back(points[v][0], points[v][1], points[v][2]);
      }
      t.push_back(local[v]);
    }
    part_polygons.push_back(t);
  }
  const std::vector<std::array<std::size_t, 3> > before = polygons;
  const std::size_t points_before = points.size();
  Local_orientation_record visitor;
  CGAL::Polygon_mesh_processing::orient_polygon_soup(part_points, part_polygons,
                                                     CGAL::parameters::visitor(Local_orientation_visitor(&visitor)));
  auto interior = [&](std::size_t v) { // all its triangles in the part
    for(std::size_t c = first[v]; c < first[v + 1]; ++c)
      if(!in_part[star[c]])
        return false;
    return true;
  };
  // the part's new points: kept for interior points, else the original again
  std::vector<std::size_t> to_global(global);
  to_global.resize(part_points.size(), std::size_t(-1));
  std::size_t kept = 0;
  for(const auto& d : visitor.duplicated)
  {
    const std::size_t original = to_global[d.first];
    if(interior(original))
    {
      to_global[d.second] = points.size();
      points.push_back(points[original]);
      ++kept;
    }
    else
      to_global[d.second] = original;
  }
  for(std::size_t i = 0; i < part.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k)
      polygons[part[i]][k] = to_global[part_polygons[i][k]];
  // each connected piece of the part: the orientation most of its edges with the rest agree with
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edge_faces; // the part's edges
    for(std::size_t f : part)
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % 3];
        edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
      }
    boost::disjoint_sets_with_storage<> pieces(m);
    for(const auto& ef : edge_faces)
      for(std::size_t i = 1; i < ef.second.size(); ++i)
        pieces.union_set(ef.second[0], ef.second[i]);
    std::map<std::size_t, long> vote; // piece -> agreeing minus disagreeing edges with the rest
    for(std::size_t f : part)
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % 3];
        for(std::size_t c = first[std::min(a, points_before - 1)]; a < points_before && c < first[a + 1]; ++c)
        {
          const std::size_t g = star[c];
          if(in_part[g])
            continue;
          for(std::size_t j = 0; j < 3; ++j)
          {
            if(polygons[g][j] == b && polygons[g][(j + 1) % 3] == a)
              ++vote[pieces.find_set(f)];
            else if(polygons[g][j] == a && polygons[g][(j + 1) % 3] == b)
              --vote[pieces.find_set(f)];
          }
        }
      }
    for(std::size_t f : part)
      if(vote[pieces.find_set(f)] < 0)
        std::reverse(polygons[f].begin(), polygons[f].end());
  }
  // only the fans of the part's points changed: they are checked, each with all its triangles (the
  // part's, and those around it before: a part's triangle has none of the other points)
  {
    std::vector<std::size_t> check_local(points.size(), std::size_t(-1)), sub_points;
    std::vector<char> in_sub(m, 0);
    std::vector<std::array<std::size_t, 3> > sub;
    auto add_triangle = [&](std::size_t f) {
      if(in_sub[f])
        return;
      in_sub[f] = 1;
      std::array<std::size_t, 3> t;
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t v = polygons[f][k];
        if(check_local[v] == std::size_t(-1))
        {
          check_local[v] = sub_points.size();
          sub_points.push_back(v);
        }
        t[k] = check_local[v];
      }
      sub.push_back(t);
    };
    std::vector<char> of_part(points.size(), 0);
    for(std::size_t f : part)
      for(std::size_t v : polygons[f])
        of_part[v] = 1;
    for(std::size_t f : part)
      add_triangle(f);
    for(std::size_t v = 0; v < points_before; ++v)
      if(of_part[v])
        for(std::size_t c = first[v]; c < first[v + 1]; ++c)
          add_triangle(star[c]);
    bool manifold = true;
    for(std::size_t local_bad : non_manifold_points(sub_points.size(), sub))
      manifold = manifold && !of_part[sub_points[local_bad]];
    if(!manifold)
    {
      polygons = before;
      points.resize(points_before);
      return false;
    }
  }
  report.non_manifold_edges += visitor.non_manifold_edges;
  for(std::size_t v : visitor.non_manifold_vertices)
    report.non_manifold_vertices += v < global.size() && interior(global[v]) ? 1 : 0;
  report.duplicated_points += kept;
  // a triangle is reoriented when its corners, taken back to the original points, turn the other way
  std::vector<std::size_t> original(points.size());
  for(std::size_t v = 0; v < points_before; ++v)
    original[v] = v;
  for(const auto& d : visitor.duplicated)
    if(to_global[d.second] >= points_before)
      original[to_global[d.second]] = to_global[d.first];
  for(std::size_t f : part)
  {
    const auto& t = polygons[f];
    const auto& o = before[f];
    std::size_t k = 0;
    while(k < 3 && o[k] != original[t[0]])
      ++k;
    if(k < 3 && o[(k + 1) % 3] != original[t[1]])
      ++report.reoriented_faces;
  }
  return true;
}

} // namespace internal

CGAL_DENTAL_SEGMENTATION_DECL Triangle_soup read_triangle_soup(const std::string& filename)
{
  Triangle_soup soup;
  std::ifstream is(filename, std::ios::binary);
  if(!is)
    throw Input_error(filename + ": cannot open the file");
  is.seekg(0, std::ios::end);
  const std::streamoff size = is.tellg();
  is.seekg(0, std::ios::beg);
  if(size <= 0)
    throw Input_error(filename + ": the file is empty");
  const std::string ext = internal::lower_extension(filename);
  // a wrong extension: the content shows another format than the name
  const std::string content = internal::format_from_content(is, size);
  if(!content.empty() && content != ext && (ext == "ply" || ext == "stl" || ext == "obj" || ext == "off"))
    throw Input_error(filename + ": the file is named ." + ext + " but its content is " + content +
                      " (rename it to ." + content + ")");
  if(ext == "ply")
  {
    const internal::PLY_layout layout = internal::check_PLY_header(filename, is, size);
    internal::read_PLY_soup(filename, is, layout, soup);
  }
  else if(ext == "stl" || ext == "obj" || ext == "off")
  {
    if(ext == "off")
      internal::check_OFF_header(filename, is, size);
    is.close();
    internal::read_generic_soup(filename, soup);
  }
  else
    throw Input_error(filename + ": unsupported file format '" + ext +
                      "' (supported: .ply, .stl, .obj, .off)");

  if(soup.triangles.empty() && soup.polygons.empty())
    throw Input_error(filename + ": the file has no face");
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(double c : soup.points[i])
      if(!std::isfinite(c))
        throw Input_error(filename + ": point " + std::to_string(i) + " has a coordinate that is not finite");
  // the file's faces: polygons (all but the binary PLY of triangles), made triangles once their
  // indices are checked, or the binary PLY's triangles
  auto check_indices = [&](const auto& faces) {
    for(std::size_t j = 0; j < faces.size(); ++j)
      for(std::size_t v : faces[j])
        if(v >= soup.points.size())
          throw Input_error(filename + ": face " + std::to_string(j) + " refers to vertex " +
                            std::to_string(v) + " but the file has " +
                            std::to_string(soup.points.size()) + " vertices");
  };
  if(soup.polygons.empty())
    check_indices(soup.triangles);
  else
  {
    check_indices(soup.polygons);
    internal::triangulate_file_faces(filename, soup);
  }
  return soup;
}

CGAL_DENTAL_SEGMENTATION_DECL Repaired_soup repair_triangle_soup(const Triangle_soup& soup,
                                                                 bool merge_duplicate_points)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  Repaired_soup out;
  Repair_report& report = out.report;
  report.input_points = soup.points.size();
  report.input_faces = soup.number_of_file_faces();
  report.triangulated_faces = soup.triangulated_faces;

  // 1. weld points at equal positions
  std::vector<std::size_t> representative(soup.points.size());
  if(merge_duplicate_points)
  {
    representative = internal::weld_by_position(soup.points);
    for(std::size_t i = 0; i < representative.size(); ++i)
      if(representative[i] != i)
        ++report.merged_points;
  }
  else
    for(std::size_t i = 0; i < soup.points.size(); ++i)
      representative[i] = i;

  // 2. faces that repeat a vertex, and faces on the same three points as an earlier face, are left
  // out. The faces are grouped by their smallest point (a counting sort: a point has a few faces),
  // so that a face is compared only with the earlier faces of its group.
  const std::size_t nf = soup.triangles.size();
  std::vector<std::array<std::size_t, 3> > key(nf); // sorted corners
  std::vector<char> kept_face(nf, 0);
  std::vector<std::size_t> group_first(soup.points.size() + 1, 0);
  for(std::size_t j = 0; j < nf; ++j)
  {
    std::array<std::size_t, 3>& k = key[j];
    k = {{representative[soup.triangles[j][0]], representative[soup.triangles[j][1]],
          representative[soup.triangles[j][2]]}};
    if(k[0] == k[1] || k[1] == k[2] || k[0] == k[2])
    {
      ++report.degenerate_faces;
      continue;
    }
    std::sort(k.begin(), k.end());
    kept_face[j] = 1;
    ++group_first[k[0] + 1];
  }
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    group_first[i + 1] += group_first[i];
  {
    std::vector<std::size_t> fill(group_first.begin(), group_first.end() - 1), group(group_first.back());
    for(std::size_t j = 0; j < nf; ++j) // in increasing order within each group
      if(kept_face[j])
        group[fill[key[j][0]]++] = j;
    for(std::size_t g = 0; g + 1 < group_first.size(); ++g)
    {
      const std::size_t b = group_first[g], e = group_first[g + 1];
      if(e - b > 32)
      {
        // a point with many faces (not a mesh's): sorted by key, then by face
        std::sort(group.begin() + long(b), group.begin() + long(e), [&](std::size_t x, std::size_t y) {
          return key[x] != key[y] ? key[x] < key[y] : x < y;
        });
        for(std::size_t i = b + 1; i < e; ++i)
          if(key[group[i]] == key[group[i - 1]])
          {
            kept_face[group[i]] = 0;
            ++report.duplicate_faces;
          }
        continue;
      }
      for(std::size_t i = b + 1; i < e; ++i)
        for(std::size_t h = b; h < i; ++h)
          if(kept_face[group[h]] && key[group[h]] == key[group[i]])
          {
            kept_face[group[i]] = 0;
            ++report.duplicate_faces;
            break;
          }
    }
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  triangles.reserve(nf);
  std::vector<std::size_t> input_face;
  input_face.reserve(nf);
  for(std::size_t j = 0; j < nf; ++j)
    if(kept_face[j])
    {
      triangles.push_back({{representative[soup.triangles[j][0]], representative[soup.triangles[j][1]],
                            representative[soup.triangles[j][2]]}});
      input_face.push_back(j);
    }
  std::vector<std::array<std::size_t, 3> >().swap(key);

  // 3. unused points are left out, the others keep their order
  std::vector<std::size_t> new_index(soup.points.size(), std::size_t(-1));
  for(const auto& t : triangles)
    for(std::size_t v : t)
      new_index[v] = 0;
  out.points.reserve(soup.points.size());
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    if(new_index[i] == 0)
    {
      new_index[i] = out.points.size();
      out.points.push_back(soup.points[i]);
    }
    else if(representative[i] == i)
      ++report.unused_points;
  for(auto& t : triangles)
    for(std::size_t& v : t)
      v = new_index[v];

  // 4. orientation and non-manifold simplices: nothing to do for an oriented 2-manifold soup (the
  // common case, checked in one pass); CGAL PMP's orient_polygon_soup() around the points where it
  // is not, or on the whole soup when that is not enough
  const std::vector<std::size_t> bad = internal::non_manifold_points(out.points.size(), triangles);
  if(!bad.empty() && !internal::orient_around(out.points, triangles, bad, report))
  {
    std::vector<Point> points;
    points.reserve(out.points.size());
    for(const auto& p : out.points)
      points.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t> > polygons;
    polygons.reserve(triangles.size());
    for(const auto& t : triangles)
      polygons.push_back({t[0], t[1], t[2]});
    std::vector<std::array<std::size_t, 3> >().swap(triangles);
    internal::Counting_orientation_visitor visitor(&report);
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
    out.points.clear();
    for(const Point& p : points)
      out.points.push_back({{p.x(), p.y(), p.z()}});
    for(const auto& p : polygons)
      triangles.push_back({{p[0], p[1], p[2]}});
  }
  out.triangles = std::move(triangles);
  out.input_face = std::move(input_face);

  // connected components (Boost disjoint sets over the points of each face)
  {
    boost::disjoint_sets_with_storage<> sets(out.points.size());
    for(const auto& t : out.triangles)
    {
      sets.union_set(t[0], t[1]);
      sets.union_set(t[0], t[2]);
    }
    std::vector<std::size_t> faces_of_root(out.points.size(), 0);
    for(const auto& t : out.triangles)
      if(faces_of_root[sets.find_set(t[0])]++ == 0)
        ++report.connected_components;
    for(std::size_t c : faces_of_root)
      report.faces_in_largest_component = std::max(report.faces_in_largest_component, c);
  }
  return out;
}

CGAL_DENTAL_SEGMENTATION_DECL std::array<unsigned char, 3> label_color(int label)
{
  static const unsigned char palette[16][3] = {
      {230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48},  {145, 30, 180},
      {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {0, 128, 128},  {170, 110, 40},  {128, 0, 0},
      {170, 255, 195}, {128, 128, 0}, {0, 0, 128},    {255, 215, 180}};
  if(label <= 0)
    return {{205, 150, 150}};
  const unsigned char* c = palette[(label - 1) % 16];
  return {{c[0], c[1], c[2]}};
}

CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
vertex_labels_from_face_labels(std::size_t number_of_points,
                               const std::vector<std::array<std::size_t, 3> >& triangles,
                               const std::vector<int>& face_labels)
{
  // most frequent label among a vertex's faces; ties to the smallest tooth label. The labels of
  // each vertex's faces side by side (a counting sort by vertex), then a vertex's few are counted.
  const std::vector<std::size_t> first = internal::corner_offsets(number_of_points, triangles);
  std::vector<int> around(first.back());
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(std::size_t j = 0; j < triangles.size(); ++j)
      for(std::size_t v : triangles[j])
        around[fill[v]++] = face_labels[j];
  }
  std::vector<int> result(number_of_points, 0);
  for(std::size_t v = 0; v < number_of_points; ++v)
  {
    const auto b = around.begin() + long(first[v]), e = around.begin() + long(first[v + 1]);
    std::sort(b, e);
    std::size_t best = 0;
    for(auto x = b; x != e;)
    {
      auto y = x;
      while(y != e && *y == *x)
        ++y;
      const std::size_t count = std::size_t(y - x);
      // in increasing label order: a later label wins a tie only over the gingiva
      if(count > best || (count == best && result[v] == 0 && *x != 0))
      {
        best = count;
        result[v] = *x;
      }
      x = y;
    }
  }
  return result;
}

CGAL_DENTAL_SEGMENTATION_DECL void write_labeled_PLY(const std::string& filename,
                                                     const Triangle_soup& soup,
                                                     const std::vector<int>& face_labels,
                                                     const std::vector<std::string>& comments)
{
  if(face_labels.size() != soup.triangles.size())
    throw Parameter_error("write_labeled_PLY(): " + std::to_string(face_labels.size()) +
                          " labels for " + std::to_string(soup.triangles.size()) + " faces");
  const std::vector<int> vertex_labels =
      vertex_labels_from_face_labels(soup.points.size(), soup.triangles, face_labels);
  // the file's own faces when some were split, with a label each
  const bool polygons = !soup.polygons.empty();
  const std::vector<int> file_labels = polygons ? soup.labels_on_file_faces(face_labels) : std::vector<int>();
  bool large = false;
  for(const auto& f : soup.polygons)
    large = large || f.size() > 255;
  // the whole file in memory, then written at once (whole or not at all)
  std::ostringstream os;
  os << "ply\nformat binary_little_endian 1.0\n";
  for(const std::string& c : comments)
  {
    std::string line = c;
    std::replace(line.begin(), line.end(), '\n', ' ');
    os << "comment " << line << "\n";
  }
  os << "comment label 0 = gingiva, 1..K = tooth instances\n"
     << "element vertex " << soup.points.size() << "\n"
     << "property double x\nproperty double y\nproperty double z\n"
     << "property int label\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element face " << soup.number_of_file_faces() << "\n"
     << "property list " << (large ? "int" : "uchar") << " int vertex_indices\n"
     << "property int label\n"
     << "end_header\n";
  std::string bytes = os.str();
  // the body's size, then each value copied to its place
  std::size_t body = soup.points.size() * 31;
  if(!polygons)
    body += soup.triangles.size() * 17;
  for(const auto& f : soup.polygons)
    body += (large ? 4 : 1) + 4 * f.size() + 4;
  std::size_t at = bytes.size();
  bytes.resize(at + body);
  internal::Little_endian_writer out{&bytes[0] + at};
  for(std::size_t i = 0; i < soup.points.size(); ++i)
  {
    for(double c : soup.points[i])
      out.put(c);
    out.put(std::int32_t(vertex_labels[i]));
    const auto rgb = label_color(vertex_labels[i]);
    out.bytes(rgb.data(), 3);
  }
  for(std::size_t j = 0; j < soup.triangles.size() && !polygons; ++j)
  {
    const unsigned char three = 3;
    out.bytes(&three, 1);
    for(std::size_t v : soup.triangles[j])
      out.put(static_cast<std::int32_t>(v));
    out.put(std::int32_t(face_labels[j]));
  }
  for(std::size_t j = 0; j < soup.polygons.size(); ++j)
  {
    if(large)
      out.put(static_cast<std::int32_t>(soup.polygons[j].size()));
    else
    {
      const unsigned char k = static_cast<unsigned char>(soup.polygons[j].size());
      out.bytes(&k, 1);
    }
    for(std::size_t v : soup.polygons[j])
      out.put(static_cast<std::int32_t>(v));
    out.put(std::int32_t(file_labels[j]));
  }
  CGAL_assertion(out.at == &bytes[0] + bytes.size());
  internal::write_whole_file(filename, bytes);
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_IO_INTERNAL_LABELED_MESH_IMPL_H
