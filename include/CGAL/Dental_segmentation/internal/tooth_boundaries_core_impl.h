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

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

// Boost's max flow trips GCC's -Wmaybe-uninitialized on its own iterators (a false positive)
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic pop
#endif

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <queue>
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

// the mean over the face's corners of `side_value()`
inline double face_side_value(const Mesh& mesh, const std::vector<double>& field, Face f, int side)
{
  double x = 0;
  for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    x += side_value(field[v], side) / 3.;
  return x;
}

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

// A minimum s-t cut (Boykov-Kolmogorov max flow): node i costs cost[i][1] on the source side,
// cost[i][0] on the sink side, and each edge (i, j, w) costs w when i and j are on different
// sides. Returns 1 for the nodes on the source side.
inline std::vector<char> minimum_cut(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                     const std::vector<double>& weights, const std::vector<std::array<double, 2> >& cost)
{
  typedef boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS> Traits;
  typedef boost::adjacency_list<
      boost::vecS, boost::vecS, boost::directedS,
      boost::property<boost::vertex_color_t, boost::default_color_type,
                      boost::property<boost::vertex_distance_t, long,
                                      boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor> > >,
      boost::property<boost::edge_capacity_t, double,
                      boost::property<boost::edge_residual_capacity_t, double,
                                      boost::property<boost::edge_reverse_t, Traits::edge_descriptor> > > >
      Graph;
  Graph g(n + 2);
  const std::size_t source = n, sink = n + 1;
  auto capacity = get(boost::edge_capacity, g);
  auto reverse = get(boost::edge_reverse, g);
  const auto arc = [&](std::size_t a, std::size_t b, double ab, double ba) {
    const auto e = boost::add_edge(a, b, g).first, r = boost::add_edge(b, a, g).first;
    put(capacity, e, ab);
    put(capacity, r, ba);
    put(reverse, e, r);
    put(reverse, r, e);
  };
  for(std::size_t i = 0; i < n; ++i)
  {
    // only the difference of the two costs matters
    const double m = (std::min)(cost[i][0], cost[i][1]);
    if(cost[i][0] > m)
      arc(source, i, cost[i][0] - m, 0.);
    if(cost[i][1] > m)
      arc(i, sink, cost[i][1] - m, 0.);
  }
  for(std::size_t k = 0; k < edges.size(); ++k)
    arc(edges[k].first, edges[k].second, weights[k], weights[k]);
  boost::boykov_kolmogorov_max_flow(g, source, sink);
  auto color = get(boost::vertex_color, g);
  std::vector<char> side(n);
  for(std::size_t i = 0; i < n; ++i)
    side[i] = get(color, i) == boost::black_color ? 1 : 0;
  return side;
}

// The cut cost of each edge for the refinement: its length times exp(-k / curvature), clamped to
// [e^-3, e^3], where k is the edge's dihedral angle over the distance between its faces' centroids
// (a normal curvature across the edge, 1/mm), positive on a concave edge (a valley) and negative on
// a convex one. Border edges cost 0 (they are never cut).
inline std::vector<double> edge_cut_costs(const Mesh& mesh, const std::vector<Epick::Point_3>& centroid, double curvature)
{
  std::vector<Epick::Vector_3> normal(mesh.number_of_faces());
  for(Face f : mesh.faces())
    normal[f] = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh);
  std::vector<double> cost(mesh.number_of_edges(), 0.);
  for(auto e : mesh.edges())
  {
    const auto h = mesh.halfedge(e), o = mesh.opposite(h);
    if(mesh.is_border(h) || mesh.is_border(o))
      continue;
    const Face f = mesh.face(h), g = mesh.face(o);
    const Epick::Point_3& p = mesh.point(mesh.source(h));
    const double length = std::sqrt(CGAL::squared_distance(p, mesh.point(mesh.target(h))));
    double dihedral = std::acos((std::max)(-1., (std::min)(1., normal[f] * normal[g])));
    // concave when the far vertex of g is on the outer side of f's plane
    if(normal[f] * (mesh.point(mesh.target(mesh.next(o))) - p) < 0)
      dihedral = -dihedral;
    const double k = dihedral / (std::max)(1e-9, std::sqrt(CGAL::squared_distance(centroid[f], centroid[g])));
    cost[e] = length * std::exp((std::max)(-3., (std::min)(3., -k / curvature)));
  }
  return cost;
}

// Moves each tooth's boundary onto the minimum of (cut cost along the boundary) + (a term keeping
// it near its isoloop), within `band` mm of it: one binary graph cut per tooth, in order, between
// the tooth and whatever surrounds it. Seed faces keep their owner. Labels by kept face.
inline void refine_labels(const Mesh& mesh, const std::vector<double>& field,
                          const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                          const std::vector<double>& chosen_level, const std::vector<double>& face_area,
                          const Boundary_options& o, std::vector<int>& label)
{
  const std::size_t nf = mesh.number_of_faces(), T = seeds.size();
  std::vector<Epick::Point_3> centroid(nf);
  for(Face f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    centroid[f] = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                 mesh.point(mesh.target(mesh.next(h))));
  }
  const std::vector<double> cut_cost = edge_cut_costs(mesh, centroid, o.refinement_curvature);
  // the owner of each seed vertex (-1 none, -2 several)
  std::vector<long> seed_owner(mesh.number_of_vertices(), -1);
  for(std::size_t t = 0; t < T; ++t)
    for(std::size_t v : seeds[t])
      seed_owner[v] = seed_owner[v] == -1 || seed_owner[v] == long(t) ? long(t) : -2;
  std::vector<std::array<double, 2> > cost;
  std::vector<std::pair<std::size_t, std::size_t> > graph_edges;
  std::vector<double> graph_weights;
  std::vector<double> distance(nf, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> node(nf, std::size_t(-1));
  for(std::size_t t = 0; t < T; ++t)
  {
    if(chosen_level[t] <= 0)
      continue;
    const int tooth = int(t) + 1;
    const int side = values[t] > 0.5 ? 1 : 0;
    const auto face_psi = [&](Face f) { return face_side_value(mesh, field, f, side); };
    // the band: faces within `band` of the tooth's boundary (Dijkstra over face centroids), but
    // not the tooth's core, whose field is more than `refinement_core` above the chosen level
    std::vector<std::size_t> band;
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    for(Face f : mesh.faces())
      if(label[f] == tooth)
        for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        {
          const Face g = mesh.face(mesh.opposite(h));
          if(g != Mesh::null_face() && label[g] != tooth)
          {
            for(Face x : {f, g})
              if(distance[x] > 0)
              {
                distance[x] = 0;
                queue.emplace(0., std::size_t(x));
              }
          }
        }
    while(!queue.empty())
    {
      const Entry e = queue.top();
      queue.pop();
      const Face f(static_cast<Mesh::size_type>(e.second));
      if(e.first > distance[f])
        continue;
      node[f] = band.size();
      band.push_back(f);
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      {
        const Face g = mesh.face(mesh.opposite(h));
        if(g == Mesh::null_face())
          continue;
        const double d = e.first + std::sqrt(CGAL::squared_distance(centroid[f], centroid[g]));
        if(d <= o.refinement_band && d < distance[g] && face_psi(g) <= chosen_level[t] + o.refinement_core)
        {
          distance[g] = d;
          queue.emplace(d, std::size_t(g));
        }
      }
    }
    if(band.empty())
      continue;
    cost.assign(band.size(), std::array<double, 2>{{0., 0.}});
    graph_edges.clear();
    graph_weights.clear();
    const double big = 1e9;
    for(std::size_t i = 0; i < band.size(); ++i)
    {
      const Face f(static_cast<Mesh::size_type>(band[i]));
      bool own_seed = false, other_seed = false;
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        own_seed = own_seed || seed_owner[v] == long(t);
        other_seed = other_seed || (seed_owner[v] != -1 && seed_owner[v] != long(t));
      }
      const double d = (face_psi(f) - chosen_level[t]) / 0.1;
      cost[i][1] += o.refinement_field * face_area[f] * (std::max)(0., -d);
      cost[i][0] += o.refinement_field * face_area[f] * (std::max)(0., d);
      if(own_seed)
        cost[i][0] += big;
      if(other_seed)
        cost[i][1] += big;
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      {
        const Face g = mesh.face(mesh.opposite(h));
        if(g == Mesh::null_face())
          continue;
        const double w = cut_cost[mesh.edge(h)];
        if(node[g] == std::size_t(-1))
          cost[i][label[g] == tooth ? 0 : 1] += w; // a fixed neighbour outside the band
        else if(node[g] > i)
        {
          graph_edges.emplace_back(i, node[g]);
          graph_weights.push_back(w);
        }
      }
    }
    const std::vector<char> graph_label = minimum_cut(band.size(), graph_edges, graph_weights, cost);
    // faces won by the tooth, and faces it lost, which take the label of a neighbour outside it
    std::vector<Face> lost;
    for(std::size_t i = 0; i < band.size(); ++i)
    {
      const Face f(static_cast<Mesh::size_type>(band[i]));
      if(graph_label[i] == 1)
        label[f] = tooth;
      else if(label[f] == tooth)
      {
        label[f] = -1;
        lost.push_back(f);
      }
    }
    for(std::size_t pass = 0; !lost.empty() && pass < band.size(); ++pass)
    {
      std::vector<Face> left;
      std::vector<std::pair<Face, int> > taken;
      for(Face f : lost)
      {
        int l = -1;
        for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        {
          const Face g = mesh.face(mesh.opposite(h));
          if(g != Mesh::null_face() && label[g] >= 0 && label[g] != tooth)
          {
            l = label[g];
            break;
          }
        }
        if(l < 0)
          left.push_back(f);
        else
          taken.emplace_back(f, l);
      }
      for(const auto& x : taken)
        label[x.first] = x.second;
      if(taken.empty())
        break;
      lost.swap(left);
    }
    for(Face f : lost)
      label[f] = 0;
    for(std::size_t f : band)
    {
      distance[f] = std::numeric_limits<double>::infinity();
      node[f] = std::size_t(-1);
    }
  }
}

// The closed polylines along the mesh edges between the faces labelled `tooth` and the others
// (or the border), each once, first point not repeated.
inline std::vector<std::vector<Epick::Point_3> > label_loops(const Mesh& mesh, const std::vector<int>& label, int tooth)
{
  std::vector<std::vector<Epick::Point_3> > loops;
  std::vector<char> used(mesh.number_of_halfedges(), 0);
  const auto on_boundary = [&](Mesh::Halfedge_index h) {
    const Face g = mesh.face(mesh.opposite(h));
    return label[mesh.face(h)] == tooth && (g == Mesh::null_face() || label[g] != tooth);
  };
  for(Face f : mesh.faces())
  {
    if(label[f] != tooth)
      continue;
    for(auto h0 : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
    {
      if(used[h0] || !on_boundary(h0))
        continue;
      std::vector<Epick::Point_3> loop;
      auto h = h0;
      while(!used[h])
      {
        used[h] = 1;
        loop.push_back(mesh.point(mesh.source(h)));
        // the next boundary halfedge of the tooth around h's target
        auto n = mesh.next(h);
        for(std::size_t turns = 0; !on_boundary(n) && turns < 64; ++turns)
          n = mesh.next(mesh.opposite(n));
        if(!on_boundary(n))
          break;
        h = n;
      }
      if(loop.size() >= 3)
        loops.push_back(std::move(loop));
    }
  }
  return loops;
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
  if(!(o.refinement_band >= 0 && o.refinement_band <= 1e3))
    throw Parameter_error("refinement_band must be in [0, 1000] mm");
  if(!(o.refinement_curvature > 0 && o.refinement_curvature <= 1e6))
    throw Parameter_error("refinement_curvature must be positive (1/mm)");
  if(!(o.refinement_field >= 0 && o.refinement_field <= 1e6))
    throw Parameter_error("refinement_field_weight must be non-negative");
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
  // the faces around each tooth's region (in increasing order) for its loops
  std::vector<std::vector<Face> > candidates(T);
  for(Face f : mesh.faces())
  {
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
  // per side, the value whose super-level sets are that side's regions (since every level is
  // above 0.5, the other side's vertices are below it anyway, and the isolines are where the
  // linearly interpolated field reaches the level, as in cut_along_isoloops())
  std::vector<double> side_field[2];
  for(int s = 0; s < 2; ++s)
  {
    side_field[s].resize(nv);
    for(std::size_t v = 0; v < nv; ++v)
      side_field[s][v] = side_value(field[v], s);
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
      b.level_loops.push_back(level_curve_points(curve, mesh, mesh.points(), value, c));
    }
  }
  // the refinement, then each tooth's area and the loops along its faces' boundary
  if(o.refinement_band > 0)
  {
    std::vector<double> chosen_level(T, 0.);
    for(std::size_t t = 0; t < T; ++t)
      chosen_level[t] = boundaries[t].level;
    refine_labels(mesh, field, seeds, values, chosen_level, face_area, o, face_label);
  }
  // a tooth left without a face (a seed patch of one vertex on a coarse mesh, or a region that
  // the refinement gave away) takes the gingiva faces around its seeds, as a seed-patch fallback
  std::vector<std::size_t> faces_of(T + 1, 0);
  for(Face f : mesh.faces())
    ++faces_of[std::size_t(face_label[f])];
  for(std::size_t t = 0; t < T; ++t)
    if(faces_of[t + 1] == 0)
    {
      Tooth_boundary& b = boundaries[t];
      b.method = "seeds";
      b.chosen = -1;
      b.level_loops.clear();
      for(std::size_t v : seeds[t])
        for(Face f : CGAL::faces_around_target(mesh.halfedge(Vertex(v)), mesh))
          if(f != Mesh::null_face() && face_label[f] == 0)
            face_label[f] = int(t) + 1;
    }
  for(Face f : mesh.faces())
    if(face_label[f] > 0)
      boundaries[std::size_t(face_label[f] - 1)].area += face_area[f];
  for(std::size_t t = 0; t < T; ++t)
    boundaries[t].loops = o.refinement_band > 0 ? label_loops(mesh, face_label, int(t) + 1) : boundaries[t].level_loops;
  return face_label;
}

CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
cut_along_isoloops(const Gingiva_cut::Mesh& mesh, const std::vector<double>& field,
                   const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                   const std::vector<double>& levels, Gingiva_cut::Mesh& out)
{
  using namespace boundaries;
  typedef Mesh::Halfedge_index Halfedge;
  const std::size_t T = seeds.size();
  if(mesh.has_garbage() || field.size() != mesh.number_of_vertices() || values.size() != T || levels.size() != T)
    throw Parameter_error("cut_along_isoloops(): the field, seeds, values and levels do not match the mesh");
  out = mesh;
  std::vector<double> phi(field);
  for(std::size_t t = 0; t < T; ++t)
  {
    const double c = levels[t];
    if(!(c > 0.5 && c < 1.))
      continue;
    const int side = values[t] > 0.5 ? 1 : 0;
    // the split along the level of the side value, then the field of the new vertices
    std::vector<double> x(phi.size());
    for(std::size_t v = 0; v < phi.size(); ++v)
      x[v] = side_value(phi[v], side);
    split_along_level(out, x, c, [](Face, Face) {});
    phi.resize(x.size(), side_value(c, side));
  }
  // the labels: per tooth, the faces above its level that are connected to its seeds
  std::vector<int> label(out.number_of_faces(), 0);
  for(std::size_t t = 0; t < T; ++t)
  {
    const double c = levels[t];
    if(!(c > 0.5 && c < 1.))
      continue;
    const int side = values[t] > 0.5 ? 1 : 0;
    const auto face_above = [&](Face f) { return face_side_value(out, phi, f, side) > c; };
    std::vector<char> seed(out.number_of_vertices(), 0);
    for(std::size_t v : seeds[t])
      seed[v] = 1;
    std::vector<Face> stack;
    for(Face f : out.faces())
      if(label[f] == 0 && face_above(f))
        for(Vertex v : CGAL::vertices_around_face(out.halfedge(f), out))
          if(seed[v])
          {
            label[f] = int(t) + 1;
            stack.push_back(f);
            break;
          }
    while(!stack.empty())
    {
      const Face f = stack.back();
      stack.pop_back();
      for(Halfedge h : CGAL::halfedges_around_face(out.halfedge(f), out))
      {
        const Face g = out.face(out.opposite(h));
        if(g != Mesh::null_face() && label[g] == 0 && face_above(g))
        {
          label[g] = int(t) + 1;
          stack.push_back(g);
        }
      }
    }
  }
  return label;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_IMPL_H
