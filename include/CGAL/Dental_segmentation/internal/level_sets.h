// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_LEVEL_SETS_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_LEVEL_SETS_H

// Level sets of a piecewise-linear vertex function on a triangle mesh: the curves {f = c}, traced
// face to face through the edges they cross. Used for the plane sweep of the gingiva cut (the
// planes are level sets of the height) and for the isolines of the harmonic field; and the split
// of a Surface_mesh along one level set (the gingiva cut, the exact cut along the isoloops).

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// One connected curve of a level set. `crossings` are the halfedges it crosses, in order, each
// seen from the face the curve leaves through it (an open curve starts with the border edge it
// enters through); `closed` is false when the curve runs from the mesh's border to its border.
template <typename HalfedgeDescriptor>
struct Level_curve
{
  std::vector<HalfedgeDescriptor> crossings;
  bool closed = false;
};

// whether a vertex value counts as above the level: values equal to the level count as above, so
// that every crossing is strictly inside an edge or at its upper end, and a face is crossed
// through exactly two of its edges or none
inline bool at_or_above(double value, double level) { return value >= level; }

// The parameter of the crossing on `h`: the point is source + t (target - source).
template <typename TriangleMesh, typename ValueMap>
double crossing_parameter(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                          const TriangleMesh& mesh, const ValueMap& value, double level)
{
  const double a = get(value, source(h, mesh)), b = get(value, target(h, mesh));
  const double d = b - a;
  return d != 0 ? std::min(1., std::max(0., (level - a) / d)) : 0.5;
}

// The halfedges of face `f` that the level crosses (none or two).
template <typename TriangleMesh, typename ValueMap>
int face_crossings(typename boost::graph_traits<TriangleMesh>::face_descriptor f, const TriangleMesh& mesh,
                   const ValueMap& value, double level,
                   typename boost::graph_traits<TriangleMesh>::halfedge_descriptor out[2])
{
  int n = 0;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
  {
    const bool s = at_or_above(get(value, source(h, mesh)), level);
    const bool t = at_or_above(get(value, target(h, mesh)), level);
    if(s != t && n < 2)
      out[n++] = h;
  }
  return n == 2 ? 2 : 0;
}

// All curves of the level set {value = level}. Open curves first (traced from one border end to
// the other), then closed loops. Linear in the number of crossed faces after one pass over the
// faces.
// `candidate_faces` must hold every face the level crosses (for example the faces whose value
// range spans it); the others are skipped.
template <typename TriangleMesh, typename ValueMap, typename FaceRange>
std::vector<Level_curve<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> >
trace_level_set(const TriangleMesh& mesh, const ValueMap& value, double level, const FaceRange& candidate_faces)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  std::vector<Level_curve<halfedge_descriptor> > curves;
  std::vector<face_descriptor> crossed;
  for(face_descriptor f : candidate_faces)
  {
    halfedge_descriptor h[2];
    if(face_crossings(f, mesh, value, level, h) == 2)
      crossed.push_back(f);
  }
  if(crossed.empty())
    return curves;
  std::unordered_set<face_descriptor> visited;
  visited.reserve(crossed.size() * 2);
  // the exit of face f when entered through `in` (one of its two crossed halfedges)
  auto exit_of = [&](face_descriptor f, halfedge_descriptor in) {
    halfedge_descriptor h[2];
    face_crossings(f, mesh, value, level, h);
    return h[0] == in ? h[1] : h[0];
  };
  // walks from face f entered through `in`, until the border or back to `stop`
  auto walk = [&](face_descriptor f, halfedge_descriptor in, Level_curve<halfedge_descriptor>& curve,
                  face_descriptor stop) {
    while(true)
    {
      visited.insert(f);
      const halfedge_descriptor out = exit_of(f, in);
      curve.crossings.push_back(out);
      const halfedge_descriptor opp = opposite(out, mesh);
      if(is_border(opp, mesh))
        return false;
      const face_descriptor next = face(opp, mesh);
      if(next == stop)
        return true;
      if(visited.count(next))
        return false; // cannot happen on a manifold mesh; stops a walk on a corrupt one
      f = next;
      in = opp;
    }
  };
  // open curves: start at a crossed face with a crossed border edge
  for(face_descriptor f : crossed)
  {
    if(visited.count(f))
      continue;
    halfedge_descriptor h[2];
    face_crossings(f, mesh, value, level, h);
    for(int k = 0; k < 2; ++k)
      if(is_border(opposite(h[k], mesh), mesh) && !visited.count(f))
      {
        Level_curve<halfedge_descriptor> curve;
        curve.crossings.push_back(h[k]);
        walk(f, h[k], curve, GT::null_face());
        curve.closed = false;
        curves.push_back(curve);
      }
  }
  // closed loops
  for(face_descriptor f : crossed)
  {
    if(visited.count(f))
      continue;
    halfedge_descriptor h[2];
    face_crossings(f, mesh, value, level, h);
    Level_curve<halfedge_descriptor> curve;
    // entered through h[0]: the walk ends when it comes back into f through it
    curve.closed = walk(f, h[0], curve, f);
    curves.push_back(curve);
  }
  return curves;
}

template <typename TriangleMesh, typename ValueMap>
std::vector<Level_curve<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> >
trace_level_set(const TriangleMesh& mesh, const ValueMap& value, double level)
{
  return trace_level_set(mesh, value, level, faces(mesh));
}

// The points of a curve: one per crossing, at `position(h, t)` for the crossing parameter t.
template <typename TriangleMesh, typename VertexPointMap, typename ValueMap, typename HalfedgeDescriptor>
std::vector<typename boost::property_traits<VertexPointMap>::value_type>
level_curve_points(const Level_curve<HalfedgeDescriptor>& curve, const TriangleMesh& mesh, const VertexPointMap& vpm,
                   const ValueMap& value, double level)
{
  std::vector<typename boost::property_traits<VertexPointMap>::value_type> points;
  points.reserve(curve.crossings.size());
  for(HalfedgeDescriptor h : curve.crossings)
  {
    const double t = crossing_parameter(h, mesh, value, level);
    const auto& a = get(vpm, source(h, mesh));
    points.push_back(a + t * (get(vpm, target(h, mesh)) - a));
  }
  return points;
}


// Splits `mesh` (a triangle Surface_mesh) along the level set {x = c} of the vertex values `x`
// (linear on each face): every edge whose ends are strictly on both sides of c is split where x
// reaches c, every face through its two vertices on the level (unless they share an edge), and the
// quadrangles this leaves along their shorter diagonal, so that every face is a triangle wholly on
// one side (all its values >= c or all <= c). `x` gets the value c for each new vertex, and
// `on_new_face(new_face, old_face)` is called for each face made from a face. No predicate and no
// exact construction is used, so degenerate and self-intersecting faces are no problem. With
// `reserve`, the mesh makes room at once for what the split adds (for one split of a large mesh:
// grown one by one, its halfedge array doubled, 150 MB at 1.6M faces; a caller that splits the
// same mesh many times lets it grow by doubling).
template <typename Mesh, typename OnNewFace>
void split_along_level(Mesh& mesh, std::vector<double>& x, double c, const OnNewFace& on_new_face,
                       bool reserve = false)
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Face_index Face;
  typedef typename Mesh::Halfedge_index Halfedge;
  x.resize(mesh.num_vertices(), c);
  std::vector<char> on_level(mesh.num_vertices(), 0);
  for(Vertex v : mesh.vertices())
    on_level[v] = x[v] == c ? 1 : 0;
  std::vector<Halfedge> crossed;
  for(auto e : mesh.edges())
  {
    const Halfedge h = mesh.halfedge(e);
    const double xa = x[mesh.source(h)], xb = x[mesh.target(h)];
    if((xa < c && xb > c) || (xa > c && xb < c))
      crossed.push_back(h);
  }
  // a vertex and an edge per crossed edge, and at most two faces and two edges for each of the
  // faces on its two sides
  if(reserve)
    mesh.reserve(mesh.num_vertices() + crossed.size(), mesh.num_edges() + 5 * crossed.size(),
                 mesh.num_faces() + 4 * crossed.size());
  for(Halfedge h : crossed)
  {
    const Vertex a = mesh.source(h), b = mesh.target(h);
    const double w = (c - x[a]) / (x[b] - x[a]);
    const auto p = mesh.point(a) + w * (mesh.point(b) - mesh.point(a));
    const Vertex v = mesh.target(CGAL::Euler::split_edge(h, mesh)); // the new vertex, between a and b
    mesh.point(v) = p;
    x.resize((std::max)(x.size(), std::size_t(v) + 1), c);
    on_level.resize((std::max)(on_level.size(), std::size_t(v) + 1), 0);
    x[v] = c;
    on_level[v] = 1;
  }
  const std::vector<Face> faces(mesh.faces().begin(), mesh.faces().end());
  for(Face f : faces)
  {
    std::vector<Halfedge> at_level;
    for(Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      if(on_level[mesh.target(h)])
        at_level.push_back(h);
    if(at_level.size() == 2 && mesh.next(at_level[0]) != at_level[1] && mesh.next(at_level[1]) != at_level[0])
    {
      const Halfedge h1 = at_level[0], h2 = at_level[1];
      const Halfedge made = CGAL::Euler::split_face(h1, h2, mesh);
      // `made` runs from target(h1) to target(h2); its face and its opposite's are the two parts
      const Face a = mesh.face(made), b = mesh.face(mesh.opposite(made));
      if(a != f)
        on_new_face(a, f);
      if(b != f)
        on_new_face(b, f);
    }
  }
  // the quadrangles, along their shorter diagonal
  const std::vector<Face> all(mesh.faces().begin(), mesh.faces().end());
  for(Face f : all)
  {
    const Halfedge h0 = mesh.halfedge(f);
    if(mesh.next(mesh.next(mesh.next(h0))) == h0)
      continue;
    const Halfedge h1 = mesh.next(h0), h2 = mesh.next(h1), h3 = mesh.next(h2);
    const double d02 = CGAL::squared_distance(mesh.point(mesh.target(h0)), mesh.point(mesh.target(h2)));
    const double d13 = CGAL::squared_distance(mesh.point(mesh.target(h1)), mesh.point(mesh.target(h3)));
    const Halfedge made = d02 <= d13 ? CGAL::Euler::split_face(h0, h2, mesh) : CGAL::Euler::split_face(h1, h3, mesh);
    const Face a = mesh.face(made), b = mesh.face(mesh.opposite(made));
    if(a != f)
      on_new_face(a, f);
    if(b != f)
      on_new_face(b, f);
  }
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_LEVEL_SETS_H
