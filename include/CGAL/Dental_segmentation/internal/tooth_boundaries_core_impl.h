// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_IMPL_H

#include <CGAL/Dental_segmentation/internal/tooth_boundaries_core.h>
#include <CGAL/Dental_segmentation/internal/level_sets.h>
#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

namespace boundaries {

typedef Gingiva_cut::Mesh Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;

// the value whose super-level sets are the regions of a tooth on `side` (1: field, 0: 1 - field)
inline double side_value(double field, int side) { return side == 1 ? field : 1. - field; }

// the vertices of tooth t's region at level c: flood from its seeds over {side value > c}
inline std::vector<char> region_at(const Mesh& mesh, const std::vector<double>& field,
                                   const std::vector<std::size_t>& seeds, int side, double c)
{
  std::vector<char> in(mesh.number_of_vertices(), 0);
  std::vector<std::size_t> stack;
  for(std::size_t v : seeds)
    if(!in[v] && side_value(field[v], side) > c)
    {
      in[v] = 1;
      stack.push_back(v);
    }
  while(!stack.empty())
  {
    const std::size_t v = stack.back();
    stack.pop_back();
    for(Vertex u : CGAL::vertices_around_target(mesh.halfedge(Vertex(static_cast<Mesh::size_type>(v))), mesh))
      if(!in[u] && side_value(field[u], side) > c)
      {
        in[u] = 1;
        stack.push_back(u);
      }
  }
  return in;
}

} // namespace boundaries

CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
extract_tooth_boundaries(const Gingiva_cut::Mesh& mesh, const std::vector<double>& field,
                         const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                         const Boundary_options& o, std::vector<Tooth_boundary>& boundaries)
{
  using namespace boundaries;
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces(), T = seeds.size();
  if(mesh.has_garbage() || field.size() != nv || values.size() != T)
    throw Parameter_error("extract_tooth_boundaries(): the field, seeds and values do not match the mesh");
  if(o.isoline_count < 2 || o.isoline_count > 1000)
    throw Parameter_error("isoline_count must be in [2, 1000]");
  if(!(o.boundary_level > 0.5 && o.boundary_level < 1.))
    throw Parameter_error("boundary_level must be in (0.5, 1)");
  const int K = o.isoline_count;
  std::vector<double> level(static_cast<std::size_t>(K));
  for(int k = 0; k < K; ++k)
    level[std::size_t(k)] = 0.5 + 0.5 * double(k + 1) / double(K + 1);

  // which side of 0.5 each vertex is on, and its value on that side
  std::vector<int> side(nv);
  std::vector<double> psi(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    side[v] = field[v] >= 0.5 ? 1 : 0;
    psi[v] = side_value(field[v], side[v]);
  }
  std::vector<double> vertex_area(nv, 0.), face_area(nf, 0.), gradient(nf, 0.);
  {
    std::vector<Epick::Vector_3> g(nf);
    compute_face_gradients(mesh, CGAL::make_property_map(field), CGAL::make_property_map(g));
    for(Face f : mesh.faces())
    {
      gradient[f] = std::sqrt(g[f].squared_length());
      face_area[f] = CGAL::Polygon_mesh_processing::face_area(f, mesh);
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        vertex_area[v] += face_area[f] / 3.;
    }
  }
  // the levels each face crosses, per side (code 2f + side): the k with lo <= level[k] < hi,
  // from the first k whose level can reach lo (level[k] = 0.5 + (k + 1) / (2 (K + 1)))
  std::vector<std::vector<std::size_t> > crossed(static_cast<std::size_t>(K));
  for(Face f : mesh.faces())
    for(int s = 0; s < 2; ++s)
    {
      double lo = 2., hi = -1.;
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        const double x = side_value(field[v], s);
        lo = (std::min)(lo, x);
        hi = (std::max)(hi, x);
      }
      const double first = std::floor((lo - 0.5) * 2. * double(K + 1)) - 2.;
      for(int k = first > 0. ? int(first) : 0; k < K && level[std::size_t(k)] < hi; ++k)
        if(lo <= level[std::size_t(k)])
          crossed[std::size_t(k)].push_back(2 * std::size_t(f) + std::size_t(s));
    }

  // sweep the levels downwards, adding vertices in decreasing order of psi to a union-find whose
  // sets are the connected parts of {psi > c} on one side
  std::vector<std::size_t> order(nv);
  for(std::size_t i = 0; i < nv; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return psi[a] > psi[b] || (psi[a] == psi[b] && a < b);
  });
  std::vector<std::size_t> rank(nv, 0), parent(nv, 0);
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
  std::vector<double> set_area(nv, 0.);
  std::vector<char> added(nv, 0);
  boundaries.assign(T, Tooth_boundary());
  for(std::size_t t = 0; t < T; ++t)
    boundaries[t].levels.resize(std::size_t(K));
  std::size_t next = 0;
  for(int k = K - 1; k >= 0; --k)
  {
    const double c = level[std::size_t(k)];
    while(next < nv && psi[order[next]] > c)
    {
      const std::size_t v = order[next++];
      sets.make_set(v);
      added[v] = 1;
      set_area[v] = vertex_area[v];
      for(Vertex w : CGAL::vertices_around_target(mesh.halfedge(Vertex(static_cast<Mesh::size_type>(v))), mesh))
      {
        const std::size_t u = w;
        if(!added[u] || side[u] != side[v])
          continue;
        const std::size_t ru = sets.find_set(u), rv = sets.find_set(v);
        if(ru == rv)
          continue;
        const double a = set_area[ru] + set_area[rv];
        sets.link(ru, rv);
        set_area[sets.find_set(v)] = a;
      }
    }
    // boundary length and gradient per set: each crossed face adds its segment to the set of its
    // vertices above the level (they are adjacent, so in one set)
    std::unordered_map<std::size_t, std::pair<double, double> > loop;
    for(std::size_t code : crossed[std::size_t(k)])
    {
      const Face f(static_cast<Mesh::size_type>(code / 2));
      const int s = int(code % 2);
      Epick::Point_3 p[2];
      int n = 0;
      std::size_t above = nv;
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      {
        const Vertex a = mesh.source(h), b = mesh.target(h);
        const double xa = side_value(field[a], s), xb = side_value(field[b], s);
        if(xa > c && side[a] == s)
          above = a;
        if((xa > c) != (xb > c) && n < 2)
          p[n++] = mesh.point(a) + ((c - xa) / (xb - xa)) * (mesh.point(b) - mesh.point(a));
      }
      if(n != 2 || above == nv || !added[above])
        continue;
      const double length = std::sqrt(CGAL::squared_distance(p[0], p[1]));
      auto& e = loop[sets.find_set(above)];
      e.first += length;
      e.second += length * gradient[f];
    }
    // the sets holding each tooth's seeds, and whether another tooth's seeds share them
    std::unordered_map<std::size_t, long> owner;
    std::vector<std::vector<std::size_t> > roots(T);
    for(std::size_t t = 0; t < T; ++t)
    {
      const int s = values[t] > 0.5 ? 1 : 0;
      for(std::size_t v : seeds[t])
        if(added[v] && side[v] == s)
          roots[t].push_back(sets.find_set(v));
      std::sort(roots[t].begin(), roots[t].end());
      roots[t].erase(std::unique(roots[t].begin(), roots[t].end()), roots[t].end());
      for(std::size_t r : roots[t])
      {
        auto it = owner.find(r);
        if(it == owner.end())
          owner.emplace(r, long(t));
        else if(it->second != long(t))
          it->second = -1;
      }
    }
    for(std::size_t t = 0; t < T; ++t)
    {
      Isoloop_level& l = boundaries[t].levels[std::size_t(k)];
      l.level = c;
      l.parts = roots[t].size();
      l.valid = !roots[t].empty();
      double gradient_length = 0;
      for(std::size_t r : roots[t])
      {
        l.valid = l.valid && owner[r] == long(t);
        l.area += set_area[r];
        auto it = loop.find(r);
        if(it != loop.end())
        {
          l.length += it->second.first;
          gradient_length += it->second.second;
        }
      }
      l.mean_gradient = l.length > 0 ? gradient_length / l.length : 0.;
    }
  }

  // the choice: the valid level nearest to boundary_level
  std::vector<int> vertex_label(nv, 0);
  for(std::size_t t = 0; t < T; ++t)
  {
    Tooth_boundary& b = boundaries[t];
    double best = 2.;
    for(int k = 0; k < K; ++k)
    {
      const Isoloop_level& l = b.levels[std::size_t(k)];
      if(l.valid && l.level >= o.minimum_level && std::abs(l.level - o.boundary_level) < best)
      {
        best = std::abs(l.level - o.boundary_level);
        b.chosen = k;
      }
    }
    const int s = values[t] > 0.5 ? 1 : 0;
    std::vector<char> in;
    if(b.chosen < 0)
    {
      b.method = "seeds";
      in.assign(nv, 0);
      for(std::size_t v : seeds[t])
        in[v] = 1;
    }
    else
    {
      b.method = "isoloop";
      b.level = b.levels[std::size_t(b.chosen)].level;
      in = region_at(mesh, field, seeds[t], s, b.level);
      // stability of the region's area around the chosen level
      const double a0 = b.levels[std::size_t(b.chosen)].area;
      double change = 0;
      for(const Isoloop_level& l : b.levels)
        if(l.valid && std::abs(l.level - b.level) <= 0.1 + 1e-12 && a0 > 0)
          change = (std::max)(change, std::abs(l.area - a0) / a0);
      b.stability = (std::max)(0., 1. - 2. * change);
    }
    for(std::size_t v = 0; v < nv; ++v)
      if(in[v] && vertex_label[v] == 0)
        vertex_label[v] = int(t) + 1;
  }
  std::vector<int> face_label(nf, 0);
  for(Face f : mesh.faces())
  {
    int l[3], n = 0;
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      l[n++ % 3] = vertex_label[v];
    if(l[0] > 0 && (l[0] == l[1] || l[0] == l[2]))
      face_label[f] = l[0];
    else if(l[1] > 0 && l[1] == l[2])
      face_label[f] = l[1];
  }
  // areas, and the faces around each tooth's region (in increasing order) for its loops
  std::vector<std::vector<Face> > candidates(T);
  for(Face f : mesh.faces())
  {
    if(face_label[f] > 0)
      boundaries[std::size_t(face_label[f] - 1)].area += face_area[f];
    int seen[3], n = 0;
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      const int l = vertex_label[v];
      if(l > 0 && std::find(seen, seen + n, l) == seen + n)
      {
        seen[n++] = l;
        candidates[std::size_t(l - 1)].push_back(f);
      }
    }
  }
  // per side, psi on that side and 0 on the other
  std::vector<double> side_field[2];
  for(int s = 0; s < 2; ++s)
  {
    side_field[s].resize(nv);
    for(std::size_t v = 0; v < nv; ++v)
      side_field[s][v] = side[v] == s ? psi[v] : 0.;
  }
  for(std::size_t t = 0; t < T; ++t)
  {
    Tooth_boundary& b = boundaries[t];
    if(b.chosen < 0)
      continue;
    const int s = values[t] > 0.5 ? 1 : 0;
    // the level is nudged up so that the region (> level) and the traced set (>= level) agree
    const double c = std::nextafter(b.level, 2.);
    const auto value = CGAL::make_property_map(side_field[s]);
    for(const auto& curve : trace_level_set(mesh, value, c, candidates[t]))
    {
      const auto h = curve.crossings.front();
      if(vertex_label[mesh.source(h)] != int(t) + 1 && vertex_label[mesh.target(h)] != int(t) + 1)
        continue;
      b.loops.push_back(level_curve_points(curve, mesh, mesh.points(), value, c));
    }
  }
  return face_label;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_IMPL_H
