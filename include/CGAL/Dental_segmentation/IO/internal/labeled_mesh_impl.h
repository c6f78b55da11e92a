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

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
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

inline void read_PLY_soup(const std::string& filename, std::istream& is, Triangle_soup& soup)
{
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
      soup.triangles.reserve(element.number_of_items());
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
        if(indices.size() != 3)
          throw Input_error(filename + ": face " + std::to_string(j) + " has " +
                            std::to_string(indices.size()) +
                            " vertices; only triangle meshes are supported");
        std::array<std::size_t, 3> t{{0, 0, 0}};
        for(std::size_t k = 0; k < 3; ++k)
        {
          if(indices[k] < 0)
            throw Input_error(filename + ": face " + std::to_string(j) + " has a negative vertex index");
          t[k] = static_cast<std::size_t>(indices[k]);
        }
        soup.triangles.push_back(t);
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
  soup.triangles.reserve(polygons.size());
  for(std::size_t j = 0; j < polygons.size(); ++j)
  {
    if(polygons[j].size() != 3)
      throw Input_error(filename + ": face " + std::to_string(j) + " has " +
                        std::to_string(polygons[j].size()) +
                        " vertices; only triangle meshes are supported");
    soup.triangles.push_back({{polygons[j][0], polygons[j][1], polygons[j][2]}});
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

template <typename T>
void put_le(std::ostream& os, T value)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  if(first != 1) // big-endian host
    std::reverse(bytes, bytes + sizeof(T));
  os.write(reinterpret_cast<const char*>(bytes), sizeof(T));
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
  if(ext == "ply")
    internal::read_PLY_soup(filename, is, soup);
  else if(ext == "stl" || ext == "obj" || ext == "off")
  {
    is.close();
    internal::read_generic_soup(filename, soup);
  }
  else
    throw Input_error(filename + ": unsupported file format '" + ext +
                      "' (supported: .ply, .stl, .obj, .off)");

  if(soup.triangles.empty())
    throw Input_error(filename + ": the file has no face");
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(double c : soup.points[i])
      if(!std::isfinite(c))
        throw Input_error(filename + ": point " + std::to_string(i) + " has a coordinate that is not finite");
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
    for(std::size_t v : soup.triangles[j])
      if(v >= soup.points.size())
        throw Input_error(filename + ": face " + std::to_string(j) + " refers to vertex " +
                          std::to_string(v) + " but the file has " +
                          std::to_string(soup.points.size()) + " vertices");
  return soup;
}

CGAL_DENTAL_SEGMENTATION_DECL Repaired_soup repair_triangle_soup(const Triangle_soup& soup,
                                                                 bool merge_duplicate_points)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  Repaired_soup out;
  Repair_report& report = out.report;
  report.input_points = soup.points.size();
  report.input_faces = soup.triangles.size();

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

  // 2. faces that repeat a vertex are left out
  std::vector<std::vector<std::size_t> > polygons;
  polygons.reserve(soup.triangles.size());
  std::vector<std::size_t> input_face;
  input_face.reserve(soup.triangles.size());
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
  {
    const std::size_t a = representative[soup.triangles[j][0]];
    const std::size_t b = representative[soup.triangles[j][1]];
    const std::size_t c = representative[soup.triangles[j][2]];
    if(a == b || b == c || a == c)
    {
      ++report.degenerate_faces;
      continue;
    }
    polygons.push_back({a, b, c});
    input_face.push_back(j);
  }

  // 3. unused points are left out, the others keep their order
  std::vector<std::size_t> new_index(soup.points.size(), std::size_t(-1));
  for(const auto& p : polygons)
    for(std::size_t v : p)
      new_index[v] = 0;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    if(new_index[i] == 0)
    {
      new_index[i] = points.size();
      points.emplace_back(soup.points[i][0], soup.points[i][1], soup.points[i][2]);
    }
    else if(representative[i] == i)
      ++report.unused_points;
  for(auto& p : polygons)
    for(std::size_t& v : p)
      v = new_index[v];

  // 4. orientation and non-manifold simplices (CGAL PMP)
  internal::Counting_orientation_visitor visitor(&report);
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons,
                                                     CGAL::parameters::visitor(visitor));

  out.points.reserve(points.size());
  for(const Point& p : points)
    out.points.push_back({{p.x(), p.y(), p.z()}});
  out.triangles.reserve(polygons.size());
  for(const auto& p : polygons)
    out.triangles.push_back({{p[0], p[1], p[2]}});
  out.input_face = std::move(input_face);

  // connected components (Boost disjoint sets over the points of each face)
  {
    boost::disjoint_sets_with_storage<> sets(out.points.size());
    for(const auto& t : out.triangles)
    {
      sets.union_set(t[0], t[1]);
      sets.union_set(t[0], t[2]);
    }
    std::unordered_map<std::size_t, std::size_t> faces_of_root;
    for(const auto& t : out.triangles)
      ++faces_of_root[sets.find_set(t[0])];
    report.connected_components = faces_of_root.size();
    for(const auto& kv : faces_of_root)
      report.faces_in_largest_component = std::max(report.faces_in_largest_component, kv.second);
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
  // most frequent label among a vertex's faces; ties to the smallest tooth label
  std::vector<std::vector<std::pair<int, std::size_t> > > counts(number_of_points);
  for(std::size_t j = 0; j < triangles.size(); ++j)
    for(std::size_t v : triangles[j])
    {
      auto& c = counts[v];
      auto it = std::find_if(c.begin(), c.end(),
                             [&](const std::pair<int, std::size_t>& e) { return e.first == face_labels[j]; });
      if(it == c.end())
        c.emplace_back(face_labels[j], 1);
      else
        ++it->second;
    }
  std::vector<int> result(number_of_points, 0);
  for(std::size_t v = 0; v < number_of_points; ++v)
  {
    std::size_t best = 0;
    for(const auto& e : counts[v])
    {
      const bool better = e.second > best ||
                          (e.second == best && e.first != 0 && (result[v] == 0 || e.first < result[v]));
      if(better)
      {
        best = e.second;
        result[v] = e.first;
      }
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
  std::ofstream os(filename, std::ios::binary);
  if(!os)
    throw Input_error(filename + ": cannot open the file for writing");
  const std::vector<int> vertex_labels =
      vertex_labels_from_face_labels(soup.points.size(), soup.triangles, face_labels);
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
     << "element face " << soup.triangles.size() << "\n"
     << "property list uchar int vertex_indices\n"
     << "property int label\n"
     << "end_header\n";
  for(std::size_t i = 0; i < soup.points.size(); ++i)
  {
    for(double c : soup.points[i])
      internal::put_le<double>(os, c);
    internal::put_le<std::int32_t>(os, vertex_labels[i]);
    const auto rgb = label_color(vertex_labels[i]);
    os.write(reinterpret_cast<const char*>(rgb.data()), 3);
  }
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
  {
    const unsigned char three = 3;
    os.write(reinterpret_cast<const char*>(&three), 1);
    for(std::size_t v : soup.triangles[j])
      internal::put_le<std::int32_t>(os, static_cast<std::int32_t>(v));
    internal::put_le<std::int32_t>(os, face_labels[j]);
  }
  if(!os)
    throw Input_error(filename + ": writing failed");
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_IO_INTERNAL_LABELED_MESH_IMPL_H
