// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_IO_LABELED_MESH_H
#define CGAL_DENTAL_SEGMENTATION_IO_LABELED_MESH_H

/// \file IO/labeled_mesh.h
/// Reading scans (STL, OBJ, OFF, PLY) with their per-face labels into a triangle mesh that keeps
/// a map back to the input's faces, and writing labelled binary PLY files.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/internal/config.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <fstream>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Point_hash
{
  std::size_t operator()(const std::array<double, 3>& p) const
  {
    std::size_t h = 1469598103934665603ull;
    for(double c : p)
    {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &c, sizeof(double));
      h ^= static_cast<std::size_t>(bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
    }
    return h;
  }
};

// for each point, the index of the first point at the same position (-0.0 and 0.0 are equal)
inline std::vector<std::size_t> weld_by_position(const std::vector<std::array<double, 3> >& points)
{
  std::vector<std::size_t> representative(points.size());
  std::unordered_map<std::array<double, 3>, std::size_t, Point_hash> first;
  first.reserve(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    std::array<double, 3> key = points[i];
    for(double& c : key)
      c += 0.0;
    representative[i] = first.emplace(key, i).first->second;
  }
  return representative;
}

// the rows of a compressed table of the polygons' corners by point: point p's corners are
// entries first[p] to first[p + 1] - 1 (size n + 1)
template <typename Polygons>
std::vector<std::size_t> corner_offsets(std::size_t n, const Polygons& polygons)
{
  std::vector<std::size_t> first(n + 1, 0);
  for(const auto& t : polygons)
    for(std::size_t v : t)
      ++first[v + 1];
  for(std::size_t i = 0; i < n; ++i)
    first[i + 1] += first[i];
  return first;
}

// the points of a soup of triangles on `n` points around which it is not an oriented 2-manifold,
// in increasing order: the two ends of a directed edge that is in more than one triangle (its
// triangles disagree in orientation, or the edge has more than two), and the points whose
// triangles do not form one fan (their link, the edges opposite them, is not one path or one
// cycle). Two passes over each point's corners. `Polygons`: a range of triangles, each a random-access
// range of three point indices.
template <typename Polygons>
std::vector<std::size_t> non_manifold_points(std::size_t n, const Polygons& polygons)
{
  std::vector<char> bad(n, 0);
  // the corners around each point (CSR), then each point's link: a -> b for a triangle (p, a, b)
  const std::vector<std::size_t> first = corner_offsets(n, polygons);
  // per corner of p, in p's rows: the triangle's next and previous points (a, b)
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  std::vector<std::array<std::size_t, 2> > link(3 * polygons.size());
  for(const auto& t : polygons)
  {
    link[fill[t[0]]++] = {{t[1], t[2]}};
    link[fill[t[1]]++] = {{t[2], t[0]}};
    link[fill[t[2]]++] = {{t[0], t[1]}};
  }
  // a directed edge p -> a in two triangles: a repeats among the corners of p (a point has a few
  // corners, so this is a short scan per point, not a sort of every edge)
  std::vector<std::size_t> seen(n, std::size_t(-1));
  for(std::size_t p = 0; p < n; ++p)
    for(std::size_t c = first[p]; c < first[p + 1]; ++c)
    {
      const std::size_t a = link[c][0];
      if(seen[a] == p)
      {
        bad[p] = 1;
        bad[a] = 1;
      }
      seen[a] = p;
    }
  std::vector<std::size_t> next(n), stamp(n, std::size_t(-1)), has_in(n, std::size_t(-1));
  for(std::size_t p = 0; p < n; ++p)
  {
    const std::size_t k = first[p + 1] - first[p];
    if(k == 0 || bad[p])
      continue;
    for(std::size_t c = first[p]; c < first[p + 1]; ++c)
    {
      const std::size_t a = link[c][0], b = link[c][1];
      next[a] = b;
      stamp[a] = p;
      has_in[b] = p;
    }
    // the link's vertices with no incoming edge start its paths: one at most, then a walk from
    // it (or, for a cycle, from anywhere) must pass every edge
    std::size_t starts = 0, start = std::size_t(-1);
    for(std::size_t c = first[p]; c < first[p + 1]; ++c)
    {
      const std::size_t a = link[c][0];
      if(has_in[a] != p)
      {
        ++starts;
        start = a;
      }
    }
    if(start == std::size_t(-1))
      start = link[first[p]][0];
    std::size_t steps = 0;
    for(std::size_t x = start; starts <= 1 && stamp[x] == p && steps <= k; x = next[x])
    {
      ++steps;
      if(starts == 0 && next[x] == start)
        break;
    }
    if(starts > 1 || steps != k)
      bad[p] = 1;
  }
  std::vector<std::size_t> out;
  for(std::size_t p = 0; p < n; ++p)
    if(bad[p])
      out.push_back(p);
  return out;
}

// writes `bytes` as the file `filename`, whole or not at all: into FILENAME.part.XXXXXXXX (a name
// of its own, so that two writers of the same file never rename each other's half), then renamed
// (a failed or interrupted write leaves no half-written file under the name)
inline void write_whole_file(const std::string& filename, const std::string& bytes)
{
  static std::atomic<unsigned> counter{0};
  char suffix[24];
  std::snprintf(suffix, sizeof(suffix), ".part.%08x", unsigned(std::random_device()()) ^ (counter++ * 2654435761u));
  const std::string part = filename + suffix;
  {
    std::ofstream os(part, std::ios::binary);
    if(!os)
      throw Input_error(filename + ": cannot open the file for writing");
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    os.close();
    if(!os)
    {
      std::remove(part.c_str());
      throw Input_error(filename + ": writing failed");
    }
  }
  if(std::rename(part.c_str(), filename.c_str()) != 0)
  {
    std::remove(part.c_str());
    throw Input_error(filename + ": cannot write the file (renaming " + part + " failed)");
  }
}

// whether a soup of triangles on `n` points is already an oriented 2-manifold, so that it needs no
// orientation and no cut of non-manifold simplices
inline bool is_oriented_manifold_soup(std::size_t n, const std::vector<std::vector<std::size_t> >& polygons)
{
  return non_manifold_points(n, polygons).empty();
}

// a soup's points as `Point`s and its triangles as polygons of three indices, the form of CGAL's
// polygon-soup functions (write_polygon_soup(), polygon_soup_to_polygon_mesh())
template <typename Point>
void to_polygon_soup(const std::vector<std::array<double, 3> >& soup_points,
                     const std::vector<std::array<std::size_t, 3> >& soup_triangles, std::vector<Point>& points,
                     std::vector<std::vector<std::size_t> >& polygons)
{
  points.clear();
  polygons.clear();
  points.reserve(soup_points.size());
  for(const auto& p : soup_points)
    points.emplace_back(p[0], p[1], p[2]);
  polygons.reserve(soup_triangles.size());
  for(const auto& t : soup_triangles)
    polygons.push_back({t[0], t[1], t[2]});
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDentalSegmentationIO
  \brief A triangle soup exactly as stored in a file: same points, same faces, same order.
*/
struct Triangle_soup
{
  /// the points, in file order.
  std::vector<std::array<double, 3> > points;
  /// the triangles as indices into `points`, in file order; a face of the file that is not a
  /// triangle is split into triangles, in place (see `polygons`).
  std::vector<std::array<std::size_t, 3> > triangles;
  /// one label per triangle (0 = gingiva, 1..K = teeth); empty when the file has none. The
  /// triangles of a face of the file that was split share its label.
  std::vector<int> face_labels;
  /// the file's comment lines (PLY only), without the `comment ` prefix.
  std::vector<std::string> comments;
  /// the file's own faces, as indices into `points`, when some of them are not triangles (a
  /// quad, a polygon); empty when all are. `triangles` then holds their triangulation
  /// (`CGAL::Polygon_mesh_processing::triangulate_faces()`, each face on its own).
  std::vector<std::vector<std::size_t> > polygons;
  /// when `polygons` is not empty, for each triangle the index of its face in `polygons`.
  std::vector<std::size_t> triangle_polygon;
  /// the number of the file's faces that were not triangles and were split.
  std::size_t triangulated_faces = 0;

  /// the number of the file's own faces (`polygons.size()`, or `triangles.size()` when the
  /// file's faces are all triangles).
  std::size_t number_of_file_faces() const { return polygons.empty() ? triangles.size() : polygons.size(); }

  /// labels of the file's own faces from labels of `triangles`: `triangle_labels` itself when
  /// the file's faces are all triangles, else for each face of `polygons` the label most frequent
  /// among its triangles (ties to the smallest).
  std::vector<int> labels_on_file_faces(const std::vector<int>& triangle_labels) const
  {
    if(polygons.empty())
      return triangle_labels;
    std::vector<std::map<int, std::size_t> > votes(polygons.size());
    for(std::size_t t = 0; t < triangle_labels.size() && t < triangle_polygon.size(); ++t)
      ++votes[triangle_polygon[t]][triangle_labels[t]];
    std::vector<int> labels(polygons.size(), 0);
    for(std::size_t f = 0; f < polygons.size(); ++f)
    {
      std::size_t best = 0;
      for(const auto& lv : votes[f])
        if(lv.second > best)
        {
          best = lv.second;
          labels[f] = lv.first;
        }
    }
    return labels;
  }
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief What `repair_triangle_soup()` changed to make a valid mesh of a soup.
*/
struct Repair_report
{
  std::size_t input_points = 0;           ///< points in the input
  std::size_t input_faces = 0;            ///< faces in the input
  std::size_t merged_points = 0;          ///< points removed by welding points at equal positions
  std::size_t unused_points = 0;          ///< points referenced by no face (not in the mesh)
  std::size_t degenerate_faces = 0;       ///< faces with a repeated vertex after welding (not in the mesh)
  std::size_t duplicate_faces = 0;        ///< faces on the same three points as an earlier face (not in the mesh)
  std::size_t non_manifold_edges = 0;     ///< edges with more than two faces, cut apart
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces do not form one fan, duplicated
  std::size_t duplicated_points = 0;      ///< points added to resolve non-manifoldness or orientation
  std::size_t reoriented_faces = 0;       ///< faces whose orientation was reversed
  std::size_t triangulated_faces = 0;     ///< faces of the file that were not triangles, split into triangles
  /// connected components of the repaired mesh (faces sharing a vertex are connected)
  std::size_t connected_components = 0;
  /// faces in the largest connected component
  std::size_t faces_in_largest_component = 0;
  /// what was changed, in words (for example "2 points welded, 1 duplicate face left out"); empty
  /// when nothing was.
  std::string summary() const
  {
    std::string out;
    auto add = [&out](std::size_t n, const char* one, const char* many) {
      if(n == 0)
        return;
      out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
    };
    add(triangulated_faces, "face that is not a triangle split into triangles",
        "faces that are not triangles split into triangles");
    add(merged_points, "point welded", "points welded");
    add(unused_points, "unused point left out", "unused points left out");
    add(degenerate_faces, "degenerate face left out", "degenerate faces left out");
    add(duplicate_faces, "duplicate face left out", "duplicate faces left out");
    add(non_manifold_edges, "non-manifold edge cut apart", "non-manifold edges cut apart");
    add(non_manifold_vertices, "non-manifold vertex split", "non-manifold vertices split");
    add(reoriented_faces, "face reoriented", "faces reoriented");
    return out;
  }
  /// `true` when the mesh is the input as it was (no change at all).
  bool unchanged() const
  {
    return merged_points == 0 && unused_points == 0 && degenerate_faces == 0 && duplicate_faces == 0 &&
           non_manifold_edges == 0 && non_manifold_vertices == 0 && duplicated_points == 0 &&
           reoriented_faces == 0 && triangulated_faces == 0;
  }
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief A soup made a valid, oriented 2-manifold polygon soup, with a map to the input faces.
*/
struct Repaired_soup
{
  std::vector<std::array<double, 3> > points;         ///< the points of the valid soup
  std::vector<std::array<std::size_t, 3> > triangles; ///< the triangles of the valid soup
  /// for each triangle of `triangles`, the index of the input face it is.
  std::vector<std::size_t> input_face;
  Repair_report report;                                ///< what was changed
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief reads the file `filename` as a triangle soup, whatever its format.

  PLY (ASCII or binary, with an optional per-face integer property `label`) is read directly;
  STL (ASCII or binary), OBJ and OFF through `CGAL::IO::read_polygon_soup()`. Nothing is merged,
  dropped or reordered.

  \throws Input_error, with the file name and the problem, when the file cannot be opened, is
  empty, shows another format than its extension (a PLY, OFF or STL signature), has a PLY header
  that its size cannot hold, cannot be parsed, has no face, has a face of fewer than three
  vertices, has an index out of range, or has a coordinate that is not finite.

  A face of more than three vertices (a quad, a polygon) is split into triangles by
  `CGAL::Polygon_mesh_processing::triangulate_faces()`; the file's faces are kept in
  `Triangle_soup::polygons`, and `write_labeled_PLY()` writes them back with a label each.
*/
CGAL_DENTAL_SEGMENTATION_DECL Triangle_soup read_triangle_soup(const std::string& filename);

/*!
  \ingroup PkgDentalSegmentationIO
  \brief makes a valid oriented 2-manifold polygon soup of `soup`.

  In this order: points at equal positions are welded (when `merge_duplicate_points` is `true`),
  faces that then repeat a vertex or lie on the same three points as an earlier face (in either
  orientation) are left out, unused points are left out, and
  `CGAL::Polygon_mesh_processing::orient_polygon_soup()` orients the faces and duplicates the
  points at non-manifold edges and vertices. No face is reordered, and every kept face remembers
  its input face in `Repaired_soup::input_face`.
*/
CGAL_DENTAL_SEGMENTATION_DECL Repaired_soup repair_triangle_soup(const Triangle_soup& soup,
                                                                 bool merge_duplicate_points = true);

/*!
  \ingroup PkgDentalSegmentationIO
  \brief writes a binary little-endian PLY file with per-face labels and per-vertex labels and
  colours.

  The vertices and faces are those of `soup`, in the same order. `face_labels` (one per triangle of
  `soup`, 0 = gingiva, 1..K = teeth) is written as the face property `int label`; when the file's
  faces were not all triangles, the faces written are the file's own (`Triangle_soup::polygons`),
  each with the label most frequent among its triangles; each vertex gets the
  `int label` most frequent among its faces (ties go to the smallest tooth label) and the colour
  `label_color()` of that label, so that any viewer shows the teeth. The file's comments are
  `comments` (one line each).

  \throws Input_error when the file cannot be written, Parameter_error when `face_labels` does
  not have one label per face.
*/
CGAL_DENTAL_SEGMENTATION_DECL void write_labeled_PLY(const std::string& filename,
                                                     const Triangle_soup& soup,
                                                     const std::vector<int>& face_labels,
                                                     const std::vector<std::string>& comments = {});

/*!
  \ingroup PkgDentalSegmentationIO
  \brief the display colour of a label: grey-pink for the gingiva (0), then a fixed palette of
  16 distinct colours for the teeth, repeated.
*/
CGAL_DENTAL_SEGMENTATION_DECL std::array<unsigned char, 3> label_color(int label);

/*!
  \ingroup PkgDentalSegmentationIO
  \brief the label of each vertex from per-face labels: the most frequent label among the
  vertex's faces, ties to the smallest tooth label; vertices with no face get 0.
*/
CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
vertex_labels_from_face_labels(std::size_t number_of_points,
                               const std::vector<std::array<std::size_t, 3> >& triangles,
                               const std::vector<int>& face_labels);

/*!
  \ingroup PkgDentalSegmentationIO
  \brief A scan read into a triangle mesh, with the maps between the mesh's faces and the input's.

  \tparam TriangleMesh a model of `MutableFaceGraph` whose points are `Point_3` of a \cgal kernel.
*/
template <typename TriangleMesh>
struct Scan
{
  /// face descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  Triangle_soup input;  ///< the file's soup, as it was
  TriangleMesh mesh;    ///< the repaired mesh
  /// for each input face, its face of `mesh`, or a null face when it is not in the mesh.
  std::vector<face_descriptor> mesh_face;
  /// for each face of `mesh`, in the order of `faces(mesh)`, its input face.
  std::vector<std::size_t> input_face;
  Repair_report report; ///< what the repair changed
  /// seconds spent by `read_scan()` in each of its stages.
  struct Times
  {
    double read = 0;   ///< the file into `input`
    double repair = 0; ///< the checks and repairs of the soup
    double mesh = 0;   ///< building `mesh` and the face maps
  };
  /// seconds spent by `read_scan()`: reading the file into `input`, repairing the soup, and
  /// building `mesh`.
  Times times;

  /// `true` when the file had per-face labels.
  bool has_labels() const { return !input.face_labels.empty(); }

  /// the file's labels on the faces of `mesh`, in the order of `faces(mesh)` (empty when the
  /// file had none).
  std::vector<int> labels_on_mesh_faces() const
  {
    std::vector<int> labels;
    if(!has_labels())
      return labels;
    labels.reserve(input_face.size());
    for(std::size_t i : input_face)
      labels.push_back(input.face_labels[i]);
    return labels;
  }

  /*!
    \brief the labels of the input's faces from labels of the mesh's faces.

    `mesh_labels` is a readable property map from the mesh's faces to `int`. Input faces that
    are not in the mesh (degenerate faces) take the most frequent label of the mesh faces that
    share a welded point with them, or 0.
  */
  template <typename FaceLabelMap>
  std::vector<int> labels_on_input_faces(const FaceLabelMap& mesh_labels) const
  {
    std::vector<int> result(input.triangles.size(), 0);
    std::vector<std::size_t> missing;
    for(std::size_t i = 0; i < input.triangles.size(); ++i)
    {
      if(mesh_face[i] == boost::graph_traits<TriangleMesh>::null_face())
        missing.push_back(i);
      else
        result[i] = get(mesh_labels, mesh_face[i]);
    }
    if(missing.empty())
      return result;
    // welded point -> labels of the faces around it
    const std::vector<std::size_t> welded = internal::weld_by_position(input.points);
    std::unordered_map<std::size_t, std::map<int, std::size_t> > around;
    for(std::size_t i = 0; i < input.triangles.size(); ++i)
      if(mesh_face[i] != boost::graph_traits<TriangleMesh>::null_face())
        for(std::size_t k = 0; k < 3; ++k)
          ++around[welded[input.triangles[i][k]]][result[i]];
    for(std::size_t i : missing)
    {
      std::map<int, std::size_t> votes;
      for(std::size_t k = 0; k < 3; ++k)
      {
        auto it = around.find(welded[input.triangles[i][k]]);
        if(it != around.end())
          for(const auto& lv : it->second)
            votes[lv.first] += lv.second;
      }
      std::size_t best = 0;
      for(const auto& lv : votes)
        if(lv.second > best)
        {
          best = lv.second;
          result[i] = lv.first;
        }
    }
    return result;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// room in `mesh` for the mesh of `r` at once, so that its arrays are not reallocated, twice as
// large, as it grows: 3/2 edges per face, and half an edge per border edge, of which a scan has
// far fewer than one per 25 faces; more would only grow the arrays
template <typename TriangleMesh>
void reserve_for_soup(TriangleMesh& mesh, const Repaired_soup& r)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  reserve(mesh, static_cast<typename GT::vertices_size_type>(r.points.size()),
          static_cast<typename GT::edges_size_type>(3 * r.triangles.size() / 2 + r.triangles.size() / 50 + 1024),
          static_cast<typename GT::faces_size_type>(r.triangles.size()));
}

template <typename T>
struct Is_surface_mesh : std::false_type
{
};
template <typename P>
struct Is_surface_mesh<CGAL::Surface_mesh<P> > : std::true_type
{
};

// Builds the empty Surface_mesh `m` of the triangle soup `r` halfedge by halfedge (point i is
// vertex i, triangle i face i), in a pass over the triangles' corners, instead of one
// Euler::add_face() per triangle, which looks up each edge among its points' halfedges and
// patches the border around them (11-13 ms at 100k faces in `segment_teeth`, this 8). The mesh is
// the one Euler::add_face() builds, link for link: the edges in the order of the corners, each
// face's halfedge its last corner's, a point's halfedge the one coming in on the border where it
// has one, else the one of its last triangle's corner that comes in (the border halfedge that
// Euler::add_face() left there before that triangle closed the fan; test
// LabeledMeshIO.DirectMeshBuildIsEulerAddFaces). Returns false when the soup is no oriented
// 2-manifold mesh (a corner repeated, a directed edge twice, a point with two borders or two fans
// of triangles): then `m` must be cleared, and Euler::add_face() handles it.
template <typename P>
bool build_surface_mesh_directly(const Repaired_soup& r, CGAL::Surface_mesh<P>& m)
{
  typedef CGAL::Surface_mesh<P> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;
  const std::size_t n = r.points.size(), nf = r.triangles.size();
  if(n >= std::size_t(UINT32_MAX) || 3 * nf >= std::size_t(UINT32_MAX))
    return false;
  // each point's corners (corner 3f + k runs from the triangle's point k to its point k + 1),
  // grouped by the point they start from, with the points they go to side by side
  std::vector<std::uint32_t> first(n + 1, 0);
  for(const auto& t : r.triangles)
    for(std::size_t k = 0; k < 3; ++k)
    {
      if(t[k] >= n || t[k] == t[(k + 1) % 3])
        return false;
      ++first[t[k] + 1];
    }
  for(std::size_t i = 0; i < n; ++i)
    first[i + 1] += first[i];
  std::vector<std::uint32_t> from(3 * nf), to(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t k = 0; k < 3; ++k)
    {
      from[3 * f + k] = std::uint32_t(r.triangles[f][k]);
      to[3 * f + k] = std::uint32_t(r.triangles[f][(k + 1) % 3]);
    }
  std::vector<std::uint32_t> corners(3 * nf), corner_to(3 * nf);
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for(std::size_t c = 0; c < 3 * nf; ++c)
    {
      const std::uint32_t i = fill[from[c]]++;
      corners[i] = std::uint32_t(c);
      corner_to[i] = to[c];
    }
  }
  auto source = [&](std::size_t c) { return std::size_t(from[c]); };
  auto target = [&](std::size_t c) { return std::size_t(to[c]); };
  // the corner from `a` to `b`, or none; false when there are two
  const std::uint32_t none = std::uint32_t(-1);
  auto corner_from_to = [&](std::size_t a, std::size_t b, std::uint32_t& found) {
    found = none;
    for(std::uint32_t i = first[a]; i < first[a + 1]; ++i)
      if(corner_to[i] == b)
      {
        if(found != none)
          return false;
        found = corners[i];
      }
    return true;
  };
  typedef typename boost::graph_traits<Mesh>::vertices_size_type VS;
  reserve_for_soup(m, r);
  for(const auto& q : r.points)
    m.add_vertex(P(q[0], q[1], q[2]));
  // the edges, in the order of the corners (as Euler::add_face() makes them); a corner without a
  // twin has a border halfedge across
  std::vector<Halfedge> halfedge_of(3 * nf);
  std::vector<char> made(3 * nf, 0), twinless(3 * nf, 0);
  for(std::size_t c = 0; c < 3 * nf; ++c)
  {
    if(made[c])
      continue;
    std::uint32_t same = none, twin = none;
    if(!corner_from_to(source(c), target(c), same) || !corner_from_to(target(c), source(c), twin))
      return false;
    const Halfedge h = m.add_edge(Vertex(VS(source(c))), Vertex(VS(target(c))));
    halfedge_of[c] = h;
    made[c] = 1;
    if(twin != none)
    {
      halfedge_of[twin] = m.opposite(h);
      made[twin] = 1;
    }
    else
      twinless[c] = 1;
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    const Face face = m.add_face();
    m.set_halfedge(face, halfedge_of[3 * f + 2]);
    for(std::size_t k = 0; k < 3; ++k)
    {
      m.set_face(halfedge_of[3 * f + k], face);
      m.set_next(halfedge_of[3 * f + k], halfedge_of[3 * f + (k + 1) % 3]);
    }
  }
  // the border: at a point on it, the border halfedge that comes in (across the twinless corner
  // that leaves it) goes on with the one that leaves (across the twinless corner that comes in);
  // a point has at most one of each
  std::vector<std::uint32_t> border_in(n, none), border_out(n, none);
  for(std::size_t c = 0; c < 3 * nf; ++c)
    if(twinless[c])
    {
      std::uint32_t& in = border_in[source(c)];
      std::uint32_t& out = border_out[target(c)];
      if(in != none || out != none)
        return false;
      in = std::uint32_t(c);
      out = std::uint32_t(c);
    }
  for(std::size_t v = 0; v < n; ++v)
  {
    if((border_in[v] == none) != (border_out[v] == none))
      return false;
    if(border_in[v] != none)
      m.set_next(m.opposite(halfedge_of[border_in[v]]), m.opposite(halfedge_of[border_out[v]]));
  }
  // each point's halfedge
  for(std::size_t c = 0; c < 3 * nf; ++c)
    m.set_halfedge(Vertex(VS(target(c))), halfedge_of[c]);
  for(std::size_t v = 0; v < n; ++v)
    if(border_in[v] != none)
      m.set_halfedge(Vertex(VS(v)), m.opposite(halfedge_of[border_in[v]]));
  // one fan of triangles around each point: going round it meets all its corners
  for(std::size_t v = 0; v < n; ++v)
  {
    const std::size_t around = first[v + 1] - first[v];
    if(around == 0)
      continue;
    const Halfedge start = m.halfedge(Vertex(VS(v)));
    Halfedge h = start;
    std::size_t met = 0, steps = 0;
    do
    {
      if(m.face(h) != Mesh::null_face())
        ++met;
      h = m.opposite(m.next(h));
    } while(h != start && met <= around && ++steps <= 2 * around + 2);
    if(h != start || met != around)
      return false;
  }
  return true;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDentalSegmentationIO
  \brief builds a mesh of a repaired soup, filling the face maps of `scan`.

  `scan.input` must already hold the soup that `repaired` was made from.
*/
template <typename TriangleMesh>
void build_scan_mesh(const Repaired_soup& repaired, Scan<TriangleMesh>& scan)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;

  // triangle i of the soup is face f of the mesh
  scan.mesh_face.assign(scan.input.triangles.size(), boost::graph_traits<TriangleMesh>::null_face());
  scan.input_face.clear();
  scan.input_face.reserve(repaired.triangles.size());
  auto is_face = [&](std::size_t i, face_descriptor f) {
    scan.mesh_face[repaired.input_face[i]] = f;
    scan.input_face.push_back(repaired.input_face[i]);
  };
  clear(scan.mesh);
  // a Surface_mesh of an oriented 2-manifold soup (what the repair makes of a scan) is built
  // directly, triangle i as face i; the rest, and any other mesh type, face by face
  if constexpr(internal::Is_surface_mesh<TriangleMesh>::value)
  {
    if(internal::build_surface_mesh_directly(repaired, scan.mesh))
    {
      typedef typename boost::graph_traits<TriangleMesh>::faces_size_type FS;
      for(std::size_t i = 0; i < repaired.triangles.size(); ++i)
        is_face(i, face_descriptor(FS(i)));
      scan.report = repaired.report;
      return;
    }
    clear(scan.mesh);
  }
  internal::reserve_for_soup(scan.mesh, repaired);
  auto vpm = get(CGAL::vertex_point, scan.mesh);
  std::vector<vertex_descriptor> vertex(repaired.points.size());
  for(std::size_t i = 0; i < repaired.points.size(); ++i)
  {
    vertex[i] = add_vertex(scan.mesh);
    put(vpm, vertex[i], Point(repaired.points[i][0], repaired.points[i][1], repaired.points[i][2]));
  }
  std::vector<vertex_descriptor> face_vertices(3);
  for(std::size_t i = 0; i < repaired.triangles.size(); ++i)
  {
    for(std::size_t k = 0; k < 3; ++k)
      face_vertices[k] = vertex[repaired.triangles[i][k]];
    face_descriptor f = CGAL::Euler::add_face(face_vertices, scan.mesh);
    if(f == boost::graph_traits<TriangleMesh>::null_face())
      throw Error("internal error: a repaired soup face could not be added to the mesh");
    is_face(i, f);
  }
  scan.report = repaired.report;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief reads a scan from `filename` into `scan`: the soup as it is in the file, and a repaired
  2-manifold oriented triangle mesh with maps between its faces and the file's.

  Every face of the file is kept in `scan.input`, and labels written back with
  `Scan::labels_on_input_faces()` and `write_labeled_PLY()` are on the file's faces, in its order.

  \tparam TriangleMesh a model of `MutableFaceGraph`
  \tparam NamedParameters a sequence of named parameters

  \cgalNamedParamsBegin
    \cgalParamNBegin{merge_duplicate_points}
      \cgalParamDescription{whether points at the same position are welded before the mesh is
        built (files such as STL store each triangle's corners separately)}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Input_error as `read_triangle_soup()`, and when no face is left after the repair.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void read_scan(const std::string& filename, Scan<TriangleMesh>& scan,
               const NamedParameters& np = parameters::default_values())
{
  const bool merge = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::merge_duplicate_points), true);
  CGAL::Real_timer timer;
  timer.start();
  scan.input = read_triangle_soup(filename);
  scan.times.read = timer.time();
  timer.reset();
  Repaired_soup repaired = repair_triangle_soup(scan.input, merge);
  if(repaired.triangles.empty())
    throw Input_error(filename + ": no valid triangle is left after the repair (all " +
                      std::to_string(scan.input.triangles.size()) + " faces are degenerate)");
  scan.times.repair = timer.time();
  timer.reset();
  build_scan_mesh(repaired, scan);
  scan.times.mesh = timer.time();
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief the triangle soup of a triangle mesh, with the faces in the order of `faces(mesh)` and
  the vertices in the order of `vertices(mesh)`.
*/
template <typename TriangleMesh>
Triangle_soup triangle_soup_of_mesh(const TriangleMesh& mesh)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Triangle_soup soup;
  auto vpm = get(CGAL::vertex_point, mesh);
  std::map<vertex_descriptor, std::size_t> index;
  for(vertex_descriptor v : vertices(mesh))
  {
    index.emplace(v, soup.points.size());
    const auto& p = get(vpm, v);
    soup.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  for(auto f : faces(mesh))
  {
    std::array<std::size_t, 3> t{{0, 0, 0}};
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
    {
      if(k == 3)
        throw Parameter_error("triangle_soup_of_mesh(): the mesh has a face that is not a triangle");
      t[k++] = index[v];
    }
    if(k != 3)
      throw Parameter_error("triangle_soup_of_mesh(): the mesh has a face that is not a triangle");
    soup.triangles.push_back(t);
  }
  return soup;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief writes `mesh` with the per-face labels `face_labels` (a readable property map from faces
  to `int`) as a labelled binary PLY file, faces in the order of `faces(mesh)`; see
  `write_labeled_PLY(const std::string&, const Triangle_soup&, const std::vector<int>&, const std::vector<std::string>&)`.
*/
template <typename TriangleMesh, typename FaceLabelMap>
void write_labeled_PLY(const std::string& filename, const TriangleMesh& mesh,
                       const FaceLabelMap& face_labels,
                       const std::vector<std::string>& comments = {})
{
  Triangle_soup soup = triangle_soup_of_mesh(mesh);
  std::vector<int> labels;
  labels.reserve(soup.triangles.size());
  for(auto f : faces(mesh))
    labels.push_back(static_cast<int>(get(face_labels, f)));
  write_labeled_PLY(filename, soup, labels, comments);
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#include <CGAL/Dental_segmentation/IO/internal/labeled_mesh_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_IO_LABELED_MESH_H
