// Helpers shared by the test files.
#ifndef CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H
#define CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include "generated_jaw.h"

#include <gtest/gtest.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <map>
#include <utility>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <string>
#include <vector>

namespace test_helpers {

// each triangle into four at its edges' midpoints (the same surface); the children of face i are
// faces 4i to 4i + 3
template <typename Mesh>
Mesh midpoint_subdivision(const Mesh& m)
{
  typedef typename Mesh::Point Point;
  std::vector<Point> points;
  std::vector<std::size_t> index(m.number_of_vertices());
  for(auto v : m.vertices())
  {
    index[v] = points.size();
    points.push_back(m.point(v));
  }
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
  const auto mid = [&](std::size_t a, std::size_t b) {
    const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
    auto it = middle.find(key);
    if(it != middle.end())
      return it->second;
    points.push_back(CGAL::midpoint(points[a], points[b]));
    middle.emplace(key, points.size() - 1);
    return points.size() - 1;
  };
  std::vector<std::array<std::size_t, 3> > triangles;
  for(auto f : m.faces())
  {
    std::array<std::size_t, 3> c;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      c[std::size_t(k++)] = index[v];
    const std::size_t ab = mid(c[0], c[1]), bc = mid(c[1], c[2]), ca = mid(c[2], c[0]);
    triangles.push_back({c[0], ab, ca});
    triangles.push_back({ab, c[1], bc});
    triangles.push_back({ca, bc, c[2]});
    triangles.push_back({ab, bc, ca});
  }
  Mesh out;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, out);
  return out;
}


inline std::string temp_path(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / "dental_segmentation_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline std::string write_text(const std::string& name, const std::string& text)
{
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// One small generated jaw per configuration, made once for the whole test program.
inline const CGAL::Dental_segmentation::Synthetic_jaw& small_jaw()
{
  static const CGAL::Dental_segmentation::Synthetic_jaw jaw = [] {
    CGAL::Dental_segmentation::Synthetic_jaw_options o;
    o.number_of_faces = 12000;
    o.seed = 7;
    return CGAL::Dental_segmentation::make_synthetic_jaw(o);
  }();
  return jaw;
}

// fdi[k] is the FDI number of label k of a generated jaw (fdi[0] = 0, the gingiva)
inline std::vector<int> fdi_of_labels(const CGAL::Dental_segmentation::Synthetic_jaw& jaw)
{
  std::vector<int> fdi(jaw.teeth.size() + 1, 0);
  for(const auto& t : jaw.teeth)
    fdi[t.label] = t.fdi;
  return fdi;
}

} // namespace test_helpers

#endif
