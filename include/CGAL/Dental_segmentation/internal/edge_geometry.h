// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_EDGE_GEOMETRY_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_EDGE_GEOMETRY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// the normal curvature across an edge between faces f and g (1/mm): their dihedral angle over the
// distance between their centroids `cf` and `cg`, positive on a concave edge (a valley: the far
// vertex `far` of g, seen from the edge's point `p`, is on the outer side of f's plane) and
// negative on a convex one; `nf`, `ng` the faces' unit normals
template <typename Vector, typename Point>
double crease_curvature(const Vector& nf, const Vector& ng, const Point& p, const Point& far, const Point& cf,
                        const Point& cg)
{
  double dihedral = std::acos((std::max)(-1., (std::min)(1., CGAL::to_double(nf * ng))));
  if(CGAL::to_double(nf * (far - p)) < 0)
    dihedral = -dihedral;
  return dihedral / (std::max)(1e-9, std::sqrt(CGAL::to_double(CGAL::squared_distance(cf, cg))));
}

// cotangent of the angle at the vertex opposite to h in its face; +infinity for a degenerate
// (zero-area) face, 0 for a border halfedge
template <typename TriangleMesh, typename VertexPointMap>
double opposite_cotangent(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                          const TriangleMesh& mesh, const VertexPointMap& vpm)
{
  if(is_border(h, mesh))
    return 0.;
  const auto& a = get(vpm, source(h, mesh));
  const auto& b = get(vpm, target(h, mesh));
  const auto& c = get(vpm, target(next(h, mesh), mesh));
  const double ux = CGAL::to_double(a.x() - c.x()), uy = CGAL::to_double(a.y() - c.y()), uz = CGAL::to_double(a.z() - c.z());
  const double vx = CGAL::to_double(b.x() - c.x()), vy = CGAL::to_double(b.y() - c.y()), vz = CGAL::to_double(b.z() - c.z());
  const double dot = ux * vx + uy * vy + uz * vz;
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
  if(!(cross > 0.))
    return std::numeric_limits<double>::infinity();
  return dot / cross;
}

// unit vertex normals: the normalised sum of the area-weighted normals of the vertex's faces
// (each face normal computed once), in a dynamic vertex property map; 0 for isolated vertices
template <typename TriangleMesh, typename VertexPointMap>
auto area_weighted_vertex_normals(const TriangleMesh& mesh, const VertexPointMap& vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Vector_3 Vector;
  auto face_normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    const auto& a = get(vpm, source(h, mesh));
    put(face_normals, f, CGAL::cross_product(get(vpm, target(h, mesh)) - a, get(vpm, target(next(h, mesh), mesh)) - a));
  }
  auto normals = get(CGAL::dynamic_vertex_property_t<Vector>(), mesh);
  for(auto v : vertices(mesh))
  {
    Vector n(0, 0, 0);
    if(halfedge(v, mesh) != boost::graph_traits<TriangleMesh>::null_halfedge())
      for(auto f : CGAL::faces_around_target(halfedge(v, mesh), mesh))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          n = n + get(face_normals, f);
    const double l = std::sqrt(CGAL::to_double(n.squared_length()));
    put(normals, v, l > 0 ? n / l : n);
  }
  return normals;
}

// for each edge, in the order of edges(mesh), whether one of its vertices is flagged
// (concave_vertex: a readable vertex property map to bool)
template <typename TriangleMesh, typename VertexFlagMap>
std::vector<bool> edges_with_a_flagged_vertex(const TriangleMesh& mesh, const VertexFlagMap& concave_vertex)
{
  std::vector<bool> out;
  for(auto e : edges(mesh))
  {
    const auto h = halfedge(e, mesh);
    out.push_back(get(concave_vertex, source(h, mesh)) || get(concave_vertex, target(h, mesh)));
  }
  return out;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_EDGE_GEOMETRY_H
