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
#include <CGAL/Dental_segmentation/internal/edge_geometry.h>
#include <CGAL/Dental_segmentation/internal/level_sets.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>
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
#include <boost/graph/compressed_sparse_row_graph.hpp>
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
#include <map>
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

// A minimum s-t cut (Boykov-Kolmogorov max flow): node i costs cost[i][1] on the source side,
// cost[i][0] on the sink side, and each edge (i, j, w) costs w when i and j are on different
// sides. Returns 1 for the nodes on the source side.
inline std::vector<char> minimum_cut(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                     const std::vector<double>& weights, const std::vector<std::array<double, 2> >& cost)
{
  // the graph in compressed sparse rows (one allocation; the arcs of a node keep the order they
  // are added in), each arc with the index of its reverse (arcs 2k and 2k + 1)
  struct Arc
  {
    double capacity;
    std::size_t id;
  };
  typedef boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Arc> Graph;
  typedef boost::graph_traits<Graph>::edge_descriptor Edge;
  std::vector<std::pair<std::size_t, std::size_t> > arcs;
  std::vector<Arc> props;
  arcs.reserve(2 * (edges.size() + n));
  props.reserve(2 * (edges.size() + n));
  const std::size_t source = n, sink = n + 1;
  const auto arc = [&](std::size_t a, std::size_t b, double ab, double ba) {
    arcs.emplace_back(a, b);
    props.push_back(Arc{ab, props.size()});
    arcs.emplace_back(b, a);
    props.push_back(Arc{ba, props.size()});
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
  const Graph g(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), props.begin(), n + 2);
  const std::size_t E = boost::num_edges(g);
  const auto edge_index = get(boost::edge_index, g);
  std::vector<Edge> by_id(E);
  for(const Edge e : CGAL::make_range(boost::edges(g)))
    by_id[g[e].id] = e;
  std::vector<double> capacity(E), residual(E);
  std::vector<Edge> reverse(E);
  for(const Edge e : CGAL::make_range(boost::edges(g)))
  {
    const std::size_t k = get(edge_index, e);
    capacity[k] = g[e].capacity;
    reverse[k] = by_id[g[e].id ^ std::size_t(1)];
  }
  const auto vertex_index = get(boost::vertex_index, g);
  std::vector<Edge> predecessor(n + 2);
  std::vector<boost::default_color_type> color(n + 2);
  std::vector<long> distance(n + 2);
  boost::boykov_kolmogorov_max_flow(
      g, boost::make_iterator_property_map(capacity.begin(), edge_index),
      boost::make_iterator_property_map(residual.begin(), edge_index),
      boost::make_iterator_property_map(reverse.begin(), edge_index),
      boost::make_iterator_property_map(predecessor.begin(), vertex_index),
      boost::make_iterator_property_map(color.begin(), vertex_index),
      boost::make_iterator_property_map(distance.begin(), vertex_index), vertex_index, source, sink);
  std::vector<char> side(n);
  for(std::size_t i = 0; i < n; ++i)
    side[i] = color[i] == boost::black_color ? 1 : 0;
  return side;
}

// the same, from the corners' vertex indices (3 per face, as Boundary_cache::corner_vertex)
inline double face_side_value(const std::vector<std::uint32_t>& corner, const std::vector<double>& field, std::size_t f,
                              int side)
{
  double x = 0;
  for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
    x += side_value(field[corner[k]], side) / 3.;
  return x;
}

// whose seeds face f's corners are, for tooth t: 1 (bit 0) t's own, 2 (bit 1) another tooth's
// (`seed_owner` by vertex: -1 none, -2 several teeth's)
inline char face_seed_code(const std::vector<std::uint32_t>& corner, const std::vector<long>& seed_owner,
                           std::size_t f, std::size_t t)
{
  char code = 0;
  for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
  {
    const long owner = seed_owner[corner[k]];
    code = char(code | (owner == long(t) ? 1 : owner != -1 ? 2 : 0));
  }
  return code;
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
    const double k = crease_curvature(normal[f], normal[g], p, mesh.point(mesh.target(mesh.next(o))), centroid[f],
                                      centroid[g]);
    cost[e] = length * std::exp((std::max)(-3., (std::min)(3., -k / curvature)));
  }
  return cost;
}

// The refinement of tooth t: its boundary moves onto the minimum of (cut cost along the boundary)
// + (a term keeping it near its isoloop), within `band` mm of it, by one binary graph cut between
// the tooth and whatever surrounds it. Seed faces keep their owner. `label` by kept face (0 the
// gingiva, t + 1 tooth t), `own_members` holds every face given to the tooth (and maybe some it
// lost since), `own_faces` how many are its own now. What the step read and wrote goes to
// `record`, its writes (the faces whose label it changed, with their new labels) in face order;
// `label` is as it was when this returns.
// (one per thread: 32-bit entries; 24 bytes per face and 4 per vertex)
struct Refinement_workspace
{
  std::vector<double> distance;
  std::vector<std::uint32_t> node;
  std::vector<std::uint32_t> face_stamp, vertex_stamp, member_stamp;
  std::uint32_t stamp = 0;
  // the labels that the step reads and changes (a copy of the shared ones, of generation
  // `label_generation`)
  std::vector<int> label;
  std::size_t label_generation = 0;
};


inline void refine_tooth(const Mesh& mesh, const std::vector<double>& field, std::size_t t,
                         const std::vector<long>& seed_owner, int side, double chosen_level,
                         const Boundary_cache& C, const Boundary_options& o, std::vector<int>& label,
                         const std::vector<std::size_t>& own_members, std::size_t own_faces,
                         Refinement_workspace& w, Boundary_cache::Refinement& record)
{
  const std::size_t nf = mesh.number_of_faces();
  const std::uint32_t no_node = std::uint32_t(-1);
  if(w.distance.size() != nf)
  {
    w.distance.assign(nf, std::numeric_limits<double>::infinity());
    w.node.assign(nf, no_node);
    w.stamp = 0;
  }
  if(w.stamp == 0 || w.stamp == std::uint32_t(-1))
  {
    w.face_stamp.assign(nf, 0);
    w.vertex_stamp.assign(mesh.number_of_vertices(), 0);
    w.member_stamp.assign(nf, 0);
    w.stamp = 0;
  }
  ++w.stamp;
  const int tooth = int(t) + 1;
  const std::vector<std::uint32_t>& corner = C.corner_vertex;
  const std::vector<std::uint32_t>& across = C.across_face;
  const std::size_t none = nf;
  const auto face_psi = [&](std::size_t f) { return face_side_value(corner, field, f, side); };
  const auto read_face = [&](std::size_t f) {
    if(w.face_stamp[f] == w.stamp)
      return;
    w.face_stamp[f] = w.stamp;
    record.labels.emplace_back(std::uint32_t(f), label[f]);
    for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
    {
      const std::size_t v = corner[k];
      if(w.vertex_stamp[v] != w.stamp)
      {
        w.vertex_stamp[v] = w.stamp;
        record.field.emplace_back(std::uint32_t(v), field[v]);
      }
    }
  };
  record.own_faces = own_faces;
  // the band: faces within `band` of the tooth's boundary (Dijkstra over face centroids), but
  // not the tooth's core, whose field is more than `refinement_core` above the chosen level
  std::vector<std::size_t> band;
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  // the tooth's faces: those of `own_members` that are still its own
  for(std::size_t f : own_members)
    if(label[f] == tooth && w.member_stamp[f] != w.stamp)
    {
      w.member_stamp[f] = w.stamp;
      read_face(f);
      for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
      {
        const std::size_t g = across[k];
        if(g != none && label[g] != tooth)
        {
          for(std::size_t x : {f, g})
            if(w.distance[x] > 0)
            {
              w.distance[x] = 0;
              queue.emplace(0., x);
            }
        }
      }
    }
  while(!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    const std::size_t f = e.second;
    if(e.first > w.distance[f])
      continue;
    w.node[f] = std::uint32_t(band.size());
    band.push_back(f);
    read_face(f);
    for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
    {
      const std::size_t g = across[k];
      if(g == none)
        continue;
      read_face(g);
      const double d = e.first + C.across_distance[k];
      if(d > o.refinement_band || !(d < w.distance[g]))
        continue;
      // the one test that reads the field: its margin bounds the moves that keep the band
      const double margin = face_psi(g) - (chosen_level + o.refinement_core);
      record.band_margin = (std::min)(record.band_margin, std::abs(margin));
      if(margin <= 0)
      {
        w.distance[g] = d;
        queue.emplace(d, g);
      }
    }
  }
  if(band.empty())
    return;
  std::vector<std::array<double, 2> > cost(band.size(), std::array<double, 2>{{0., 0.}});
  std::vector<std::pair<std::size_t, std::size_t> > graph_edges;
  std::vector<double> graph_weights;
  const double big = 1e9;
  for(std::size_t i = 0; i < band.size(); ++i)
  {
    const std::size_t f = band[i];
    const char code = face_seed_code(corner, seed_owner, f, t);
    const bool own_seed = (code & 1) != 0, other_seed = (code & 2) != 0;
    record.seed_code.emplace_back(std::uint32_t(f), code);
    const double d = (face_psi(f) - chosen_level) / 0.1;
    cost[i][1] += o.refinement_field * C.face_area[f] * (std::max)(0., -d);
    cost[i][0] += o.refinement_field * C.face_area[f] * (std::max)(0., d);
    if(own_seed)
      cost[i][0] += big;
    if(other_seed)
      cost[i][1] += big;
    for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
    {
      const std::size_t g = across[k];
      if(g == none)
        continue;
      const double wt = C.cut_cost[C.across_edge[k]];
      if(w.node[g] == no_node)
        cost[i][label[g] == tooth ? 0 : 1] += wt; // a fixed neighbour outside the band
      else if(w.node[g] > i)
      {
        graph_edges.emplace_back(i, w.node[g]);
        graph_weights.push_back(wt);
      }
    }
  }
  const std::vector<char> graph_label = minimum_cut(band.size(), graph_edges, graph_weights, cost);
  // faces won by the tooth, and faces it lost, which take the label of a neighbour outside it
  std::vector<std::pair<std::size_t, int> > before;
  const auto set_label = [&](std::size_t f, int l) {
    if(label[f] == l)
      return;
    before.emplace_back(f, label[f]);
    label[f] = l;
  };
  std::vector<std::size_t> lost;
  for(std::size_t i = 0; i < band.size(); ++i)
  {
    const std::size_t f = band[i];
    if(graph_label[i] == 1)
      set_label(f, tooth);
    else if(label[f] == tooth)
    {
      set_label(f, -1);
      lost.push_back(f);
    }
  }
  for(std::size_t pass = 0; !lost.empty() && pass < band.size(); ++pass)
  {
    std::vector<std::size_t> left;
    std::vector<std::pair<std::size_t, int> > taken;
    for(std::size_t f : lost)
    {
      int l = -1;
      for(std::size_t k = 3 * f; k < 3 * f + 3; ++k)
      {
        const std::size_t g = across[k];
        if(g != none && label[g] >= 0 && label[g] != tooth)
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
      set_label(x.first, x.second);
    if(taken.empty())
      break;
    lost.swap(left);
  }
  for(std::size_t f : lost)
    set_label(f, 0);
  for(std::size_t f : band)
  {
    w.distance[f] = std::numeric_limits<double>::infinity();
    w.node[f] = no_node;
  }
  // each face once, with its label before the step
  std::stable_sort(before.begin(), before.end(),
                   [](const std::pair<std::size_t, int>& a, const std::pair<std::size_t, int>& b) { return a.first < b.first; });
  for(std::size_t i = 0; i < before.size(); ++i)
    if((i == 0 || before[i].first != before[i - 1].first) && label[before[i].first] != before[i].second)
      record.writes.emplace_back(std::uint32_t(before[i].first), label[before[i].first]);
  // the labels as they were (the first entry of a face is its label before the step)
  for(std::size_t i = before.size(); i-- > 0;)
    label[before[i].first] = before[i].second;
}

// The closed polylines along the mesh edges between the faces labelled `tooth` and the others
// (or the border), each once, first point not repeated.
inline std::vector<std::vector<Epick::Point_3> > label_loops(const Mesh& mesh, const std::vector<int>& label, int tooth,
                                                              const std::vector<std::size_t>& faces_of_tooth)
{
  std::vector<std::vector<Epick::Point_3> > loops;
  std::vector<char> used(mesh.number_of_halfedges(), 0);
  const auto on_boundary = [&](Mesh::Halfedge_index h) {
    const Face g = mesh.face(mesh.opposite(h));
    return label[mesh.face(h)] == tooth && (g == Mesh::null_face() || label[g] != tooth);
  };
  for(std::size_t fi : faces_of_tooth)
  {
    const Face f(static_cast<Mesh::size_type>(fi));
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

namespace boundaries {

// how many of the (increasing) levels are below x
inline int bucket_of(const std::vector<double>& level, double x)
{
  return int(std::lower_bound(level.begin(), level.end(), x) - level.begin());
}

// |grad field| on face f, as compute_face_gradients() gives it
inline double face_gradient_length(const Mesh& mesh, const std::vector<double>& field, Face f)
{
  const auto h = mesh.halfedge(f);
  const Vertex a = mesh.source(h), b = mesh.target(h), c = mesh.target(mesh.next(h));
  const Epick::Point_3 &pa = mesh.point(a), &pb = mesh.point(b), &pc = mesh.point(c);
  const Epick::Vector_3 n = CGAL::cross_product(pb - pa, pc - pa);
  const double n2 = n.squared_length();
  if(!(n2 > 0.))
    return 0.;
  const Epick::Vector_3 g = field[a] * CGAL::cross_product(n, pc - pb) + field[b] * CGAL::cross_product(n, pa - pc) +
                            field[c] * CGAL::cross_product(n, pb - pa);
  return std::sqrt((g / n2).squared_length());
}

struct Flood_workspace
{
  std::vector<std::size_t> mark, face_mark, local;
  std::size_t stamp = 0;
  std::vector<std::size_t> popped;
  std::vector<double> water;
};

// 0: not a seed, 1: a seed of tooth t only, 2: a seed of another tooth
inline char seed_code_of(const std::vector<long>& seed_owner, std::size_t v, std::size_t t)
{
  return seed_owner[v] == -1 ? 0 : (seed_owner[v] == long(t) ? 1 : 2);
}

// Tooth t's isoloop family, by a priority flood from its seeds over the side value psi (highest
// first): when a vertex v is taken, the lowest psi taken so far is the highest level c for which
// v is not in t's region yet, so the regions are the prefixes of the taken sequence, and the
// first seed of another tooth taken ends every level below (they are invalid). Levels and
// choice as in the global sweep this replaced; the invalid levels' figures are 0.
inline void compute_family(const Mesh& mesh, const std::vector<double>& field, std::size_t t,
                           const std::vector<std::size_t>& seeds, int side, const std::vector<long>& seed_owner,
                           const std::vector<double>& level, const Boundary_cache& C,
                           const Boundary_options& o, Flood_workspace& w, Boundary_cache::Family& fam)
{
  const std::vector<double>& vertex_area = C.vertex_area;
  const std::size_t nv = mesh.number_of_vertices(), K = level.size();
  if(w.mark.size() != nv || w.face_mark.size() != mesh.number_of_faces())
  {
    w.mark.assign(nv, 0);
    w.local.assign(nv, 0);
    w.face_mark.assign(mesh.number_of_faces(), 0);
    w.stamp = 0;
  }
  ++w.stamp;
  fam.seeds = seeds;
  fam.side = side;
  fam.zone.clear();
  fam.zone_bucket.clear();
  fam.zone_seed.clear();
  fam.region.clear();
  Tooth_boundary& b = fam.boundary;
  b = Tooth_boundary();
  b.levels.resize(K);
  const auto psi = [&](std::size_t v) { return side_value(field[v], side); };
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry> heap;
  const auto explore = [&](std::size_t v) {
    if(w.mark[v] == w.stamp)
      return;
    w.mark[v] = w.stamp;
    const double x = psi(v);
    fam.zone.push_back(v);
    fam.zone_bucket.push_back(bucket_of(level, x));
    fam.zone_seed.push_back(seed_code_of(seed_owner, v, t));
    if(x > level[0])
      heap.emplace(x, v);
  };
  double max_seed = -1.;
  for(std::size_t v : seeds)
  {
    explore(v);
    max_seed = (std::max)(max_seed, psi(v));
  }
  std::vector<std::size_t>& P = w.popped;
  std::vector<double>& B = w.water;
  P.clear();
  B.clear();
  double water = 2., stop = -1.;
  while(!heap.empty())
  {
    const Entry e = heap.top();
    heap.pop();
    water = (std::min)(water, e.first);
    if(seed_owner[e.second] != -1 && seed_owner[e.second] != long(t))
    {
      stop = water; // every level below is invalid
      break;
    }
    w.local[e.second] = P.size();
    P.push_back(e.second);
    B.push_back(water);
    for(std::size_t k = C.neighbor_start[e.second]; k < C.neighbor_start[e.second + 1]; ++k)
      explore(C.neighbor[k]);
  }
  // in the region at level c: taken, with a water above c
  const auto in_region = [&](std::size_t v, double c) {
    return w.mark[v] == w.stamp && w.local[v] < P.size() && P[w.local[v]] == v && B[w.local[v]] > c;
  };
  std::vector<char> valid(K, 0);
  for(std::size_t k = 0; k < K; ++k)
  {
    valid[k] = level[k] >= stop && max_seed > level[k];
    b.levels[k].level = level[k];
    b.levels[k].valid = valid[k] != 0;
  }
  // areas: prefix sums of the taken sequence
  {
    double area = 0;
    std::size_t i = 0;
    for(std::size_t kk = K; kk-- > 0;)
    {
      while(i < P.size() && B[i] > level[kk])
        area += vertex_area[P[i++]];
      if(valid[kk])
        b.levels[kk].area = area;
    }
  }
  // parts: a union-find over the taken vertices in decreasing psi
  {
    std::vector<std::size_t> order(P.size());
    for(std::size_t i = 0; i < P.size(); ++i)
      order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) {
      const double pa = psi(P[a]), pc = psi(P[c]);
      return pa > pc || (pa == pc && P[a] < P[c]);
    });
    std::vector<std::size_t> rank(P.size(), 0), parent(P.size(), 0);
    std::vector<char> added(P.size(), 0);
    boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
    std::vector<std::size_t> seed_local, roots;
    for(std::size_t v : seeds)
      if(w.mark[v] == w.stamp && w.local[v] < P.size() && P[w.local[v]] == v)
        seed_local.push_back(w.local[v]);
    std::size_t next = 0;
    for(std::size_t kk = K; kk-- > 0;)
    {
      const double c = level[kk];
      while(next < order.size() && psi(P[order[next]]) > c)
      {
        const std::size_t i = order[next++];
        sets.make_set(i);
        added[i] = 1;
        for(std::size_t k = C.neighbor_start[P[i]]; k < C.neighbor_start[P[i] + 1]; ++k)
        {
          const std::size_t u = C.neighbor[k];
          const std::size_t j = w.local[u];
          if(w.mark[u] != w.stamp || j >= P.size() || P[j] != u || !added[j])
            continue;
          const std::size_t ri = sets.find_set(i), rj = sets.find_set(j);
          if(ri != rj)
            sets.link(ri, rj);
        }
      }
      if(!valid[kk])
        continue;
      roots.clear();
      for(std::size_t i : seed_local)
        if(added[i])
          roots.push_back(sets.find_set(i));
      std::sort(roots.begin(), roots.end());
      b.levels[kk].parts = std::size_t(std::unique(roots.begin(), roots.end()) - roots.begin());
    }
  }
  // loop lengths and gradients: the faces around the taken vertices, at the levels they cross
  {
    std::vector<double> gradient_length(K, 0.);
    for(std::size_t v : P)
      for(std::size_t fk = C.incident_start[v]; fk < C.incident_start[v + 1]; ++fk)
      {
        const Face f(static_cast<Mesh::size_type>(C.incident[fk]));
        if(w.face_mark[f] == w.stamp)
          continue;
        w.face_mark[f] = w.stamp;
        double lo = 2., hi = -1.;
        for(Vertex u : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        {
          lo = (std::min)(lo, psi(u));
          hi = (std::max)(hi, psi(u));
        }
        double g = -1.;
        for(std::size_t k = std::size_t(bucket_of(level, lo)); k < K && level[k] < hi; ++k)
        {
          if(!valid[k])
            continue;
          const double c = level[k];
          Epick::Point_3 p[2];
          int n = 0;
          std::size_t above = nv;
          for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
          {
            const Vertex a = mesh.source(h), bb = mesh.target(h);
            const double xa = psi(a), xb = psi(bb);
            if(xa > c)
              above = a;
            if((xa > c) != (xb > c) && n < 2)
              p[n++] = mesh.point(a) + ((c - xa) / (xb - xa)) * (mesh.point(bb) - mesh.point(a));
          }
          if(n != 2 || above == nv || !in_region(above, c))
            continue;
          if(g < 0)
            g = face_gradient_length(mesh, field, f);
          const double length = std::sqrt(CGAL::squared_distance(p[0], p[1]));
          b.levels[k].length += length;
          gradient_length[k] += length * g;
        }
      }
    for(std::size_t k = 0; k < K; ++k)
      b.levels[k].mean_gradient = b.levels[k].length > 0 ? gradient_length[k] / b.levels[k].length : 0.;
  }
  // the choice: the valid level nearest to boundary_level
  double best = 2.;
  for(std::size_t k = 0; k < K; ++k)
  {
    const Isoloop_level& l = b.levels[k];
    if(l.valid && l.level >= o.minimum_level && std::abs(l.level - o.boundary_level) < best)
    {
      best = std::abs(l.level - o.boundary_level);
      b.chosen = int(k);
    }
  }
  if(b.chosen < 0)
  {
    b.method = "seeds";
    fam.region = seeds;
    return;
  }
  b.method = "isoloop";
  b.level = b.levels[std::size_t(b.chosen)].level;
  for(std::size_t i = 0; i < P.size() && B[i] > b.level; ++i)
    fam.region.push_back(P[i]);
  const double a0 = b.levels[std::size_t(b.chosen)].area;
  double change = 0;
  for(const Isoloop_level& l : b.levels)
    if(l.valid && std::abs(l.level - b.level) <= 0.1 + 1e-12 && a0 > 0)
      change = (std::max)(change, std::abs(l.area - a0) / a0);
  b.stability = (std::max)(0., 1. - 2. * change);
}

// whether tooth t's family of the last call holds for this field: same seeds and side, and the
// same level buckets and seed codes at every vertex its flood explored
inline bool family_holds(const Boundary_cache::Family& fam, std::size_t t, const std::vector<std::size_t>& seeds,
                         int side, const std::vector<double>& field, const std::vector<long>& seed_owner,
                         const std::vector<double>& level)
{
  if(fam.side != side || fam.seeds != seeds)
    return false;
  const std::size_t K = level.size();
  for(std::size_t i = 0; i < fam.zone.size(); ++i)
  {
    // bucket_of(level, x) == b: level[b - 1] < x <= level[b]
    const std::size_t v = fam.zone[i], b = std::size_t(fam.zone_bucket[i]);
    const double x = side_value(field[v], side);
    if((b > 0 && !(level[b - 1] < x)) || (b < K && !(x <= level[b])) ||
       seed_code_of(seed_owner, v, t) != fam.zone_seed[i])
      return false;
  }
  return true;
}

} // namespace boundaries

CGAL_DENTAL_SEGMENTATION_DECL std::vector<std::vector<std::size_t> >
refinement_phases(const std::vector<Tooth_boundary>& boundaries, const std::vector<std::vector<std::size_t> >& members,
                  const std::vector<Epick::Point_3>& centroid, const Boundary_options& o)
{
  const std::size_t T = boundaries.size();
  std::vector<CGAL::Bbox_3> box(T);
  for(std::size_t t = 0; t < T; ++t)
    for(std::size_t f : members[t + 1])
      box[t] += centroid[f].bbox();
  std::vector<int> phase(T, -1);
  std::vector<std::vector<std::size_t> > phases;
  for(std::size_t t = 0; t < T; ++t)
  {
    if(boundaries[t].chosen < 0)
      continue;
    const double g = o.refinement_band;
    const CGAL::Bbox_3 grown(box[t].xmin() - g, box[t].ymin() - g, box[t].zmin() - g, box[t].xmax() + g,
                             box[t].ymax() + g, box[t].zmax() + g);
    std::vector<char> taken(phases.size(), 0);
    for(std::size_t u = 0; u < t; ++u)
      if(phase[u] >= 0 && CGAL::do_overlap(grown, box[u]))
        taken[std::size_t(phase[u])] = 1;
    const int p = int(std::find(taken.begin(), taken.end(), char(0)) - taken.begin());
    phase[t] = p;
    if(phases.size() <= std::size_t(p))
      phases.resize(std::size_t(p) + 1);
    phases[std::size_t(p)].push_back(t);
  }
  return phases;
}

CGAL_DENTAL_SEGMENTATION_DECL void prepare_boundary_cache(const Gingiva_cut::Mesh& mesh, const Boundary_options& o,
                                                         Boundary_cache& C)
{
  using namespace boundaries;
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  if(C.mesh != static_cast<const void*>(&mesh) || C.vertices != nv || C.faces != nf || !(C.options == o))
  {
    // a new mesh (or new options): its areas and centroids, and nothing kept from a last call
    const double tolerance = C.refinement_tolerance;
    C = Boundary_cache();
    C.refinement_tolerance = tolerance;
    C.vertex_area.assign(nv, 0.);
    C.face_area.assign(nf, 0.);
    C.centroid.resize(nf);
    for(Face f : mesh.faces())
    {
      C.face_area[f] = CGAL::Polygon_mesh_processing::face_area(f, mesh);
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        C.vertex_area[v] += C.face_area[f] / 3.;
      const auto h = mesh.halfedge(f);
      C.centroid[f] = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                     mesh.point(mesh.target(mesh.next(h))));
    }
    C.corner_vertex.assign(3 * nf, 0);
    C.across_face.assign(3 * nf, std::uint32_t(nf));
    C.across_edge.assign(3 * nf, 0);
    C.across_distance.assign(3 * nf, 0.);
    for(Face f : mesh.faces())
    {
      std::size_t k = 3 * std::size_t(f);
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      {
        C.corner_vertex[k] = std::uint32_t(mesh.target(h));
        C.across_edge[k] = std::uint32_t(mesh.edge(h));
        const Face g = mesh.face(mesh.opposite(h));
        if(g != Mesh::null_face())
        {
          C.across_face[k] = std::uint32_t(g);
          C.across_distance[k] = std::sqrt(CGAL::squared_distance(C.centroid[f], C.centroid[g]));
        }
        ++k;
      }
    }
    C.neighbor_start.assign(nv + 1, 0);
    C.incident_start.assign(nv + 1, 0);
    // reserved whole (grown by doubling, their spare capacity was 67 MB at 1.6M faces): a
    // vertex's neighbours are its halfedges' sources, its faces at most as many
    C.neighbor.clear();
    C.incident.clear();
    C.neighbor.reserve(mesh.number_of_halfedges());
    C.incident.reserve(3 * nf);
    for(Vertex v : mesh.vertices())
    {
      if(mesh.halfedge(v) != Mesh::null_halfedge()) // none around an isolated vertex
      {
        for(Vertex u : CGAL::vertices_around_target(mesh.halfedge(v), mesh))
          C.neighbor.push_back(std::uint32_t(u));
        for(Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
          if(f != Mesh::null_face())
            C.incident.push_back(std::uint32_t(f));
      }
      C.neighbor_start[std::size_t(v) + 1] = std::uint32_t(C.neighbor.size());
      C.incident_start[std::size_t(v) + 1] = std::uint32_t(C.incident.size());
    }
    // the cache says whose it is only once it is whole (an allocation that fails above leaves it
    // empty and of no mesh, so that the next call starts again)
    C.mesh = &mesh;
    C.vertices = nv;
    C.faces = nf;
    C.options = o;
  }
  if(o.refinement_band > 0 &&
     (C.cut_cost.size() != mesh.number_of_edges() || C.cut_cost_curvature != o.refinement_curvature))
  {
    C.cut_cost = edge_cut_costs(mesh, C.centroid, o.refinement_curvature);
    C.cut_cost_curvature = o.refinement_curvature;
  }
}

CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
extract_tooth_boundaries(const Gingiva_cut::Mesh& mesh, const std::vector<double>& field,
                         const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                         const Boundary_options& o, std::vector<Tooth_boundary>& boundaries, Boundary_cache* cache)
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
  for(const auto& st : seeds)
    for(std::size_t v : st)
      if(v >= nv)
        throw Parameter_error("extract_tooth_boundaries(): a seed is not a vertex of the mesh");
  Boundary_cache local_cache;
  Boundary_cache& C = cache != nullptr ? *cache : local_cache;
  prepare_boundary_cache(mesh, o, C);
  const int K = o.isoline_count;
  std::vector<double> level(static_cast<std::size_t>(K));
  for(int k = 0; k < K; ++k)
    level[std::size_t(k)] = 0.5 + 0.5 * double(k + 1) / double(K + 1);
  // the owner of each seed vertex (-1 none, -2 several)
  std::vector<long> seed_owner(nv, -1);
  for(std::size_t t = 0; t < T; ++t)
    for(std::size_t v : seeds[t])
      seed_owner[v] = seed_owner[v] == -1 || seed_owner[v] == long(t) ? long(t) : -2;
  std::vector<int> side(T);
  for(std::size_t t = 0; t < T; ++t)
    side[t] = values[t] > 0.5 ? 1 : 0;
  // the teeth of the last call that are these teeth (same seeds and side): old index -> new
  std::vector<long> old_of(T, -1), new_of(C.families.size(), -1);
  {
    std::map<std::vector<std::size_t>, std::size_t> by_seeds;
    for(std::size_t i = 0; i < C.families.size(); ++i)
      by_seeds.emplace(C.families[i].seeds, i);
    for(std::size_t t = 0; t < T; ++t)
    {
      auto it = by_seeds.find(seeds[t]);
      if(it != by_seeds.end() && C.families[it->second].side == side[t] && new_of[it->second] < 0)
      {
        old_of[t] = long(it->second);
        new_of[it->second] = long(t);
      }
    }
  }
  // each tooth's family: kept when it holds, else computed
  // (each tooth's family from the field, its seeds and the mesh alone: in parallel when asked)
  std::vector<Boundary_cache::Family> families(T);
  std::vector<char> computed(T, 0);
  parallel_for_index_with<Flood_workspace>(T, o.parallel, [&](std::size_t t, Flood_workspace& flood) {
    if(old_of[t] >= 0 &&
       family_holds(C.families[std::size_t(old_of[t])], t, seeds[t], side[t], field, seed_owner, level))
      families[t] = std::move(C.families[std::size_t(old_of[t])]);
    else
    {
      compute_family(mesh, field, t, seeds[t], side[t], seed_owner, level, C, o, flood, families[t]);
      computed[t] = 1;
    }
  });
  C.computed_families = std::size_t(std::count(computed.begin(), computed.end(), char(1)));
  boundaries.assign(T, Tooth_boundary());
  std::vector<int> vertex_label(nv, 0);
  for(std::size_t t = 0; t < T; ++t)
  {
    boundaries[t] = families[t].boundary;
    for(std::size_t v : families[t].region)
      if(vertex_label[v] == 0)
        vertex_label[v] = int(t) + 1;
  }
  // each face's label (two or three corners in one region), and the faces around each tooth's
  // region (in increasing order) for its loops
  std::vector<int> face_label(nf, 0);
  std::vector<std::vector<Face> > candidates(T);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const int l[3] = {vertex_label[C.corner_vertex[3 * f]], vertex_label[C.corner_vertex[3 * f + 1]],
                      vertex_label[C.corner_vertex[3 * f + 2]]};
    if(l[0] > 0 && (l[0] == l[1] || l[0] == l[2]))
      face_label[f] = l[0];
    else if(l[1] > 0 && l[1] == l[2])
      face_label[f] = l[1];
    const Face face(static_cast<Mesh::size_type>(f));
    if(l[0] > 0)
      candidates[std::size_t(l[0] - 1)].push_back(face);
    if(l[1] > 0 && l[1] != l[0])
      candidates[std::size_t(l[1] - 1)].push_back(face);
    if(l[2] > 0 && l[2] != l[0] && l[2] != l[1])
      candidates[std::size_t(l[2] - 1)].push_back(face);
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
  parallel_for_index(T, o.parallel, [&](std::size_t t) {
    Tooth_boundary& b = boundaries[t];
    if(b.chosen < 0)
      return;
    const int s = side[t];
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
  });
  std::vector<std::size_t> faces_of(T + 1, 0);
  std::vector<std::vector<std::size_t> > members(T + 1);
  for(Face f : mesh.faces())
  {
    ++faces_of[std::size_t(face_label[f])];
    if(face_label[f] > 0)
      members[std::size_t(face_label[f])].push_back(std::size_t(f));
  }
  // the refinement, in phases: the teeth of one phase are refined at the same time (in parallel
  // when asked), each from the labels at the start of the phase, and their changes then applied
  // in tooth order; teeth whose regions come within the band of each other are in different
  // phases (refinement_phases()). A tooth's refinement is replayed when what it read is the same.
  std::vector<Boundary_cache::Refinement> refinements(T);
  C.computed_refinements = 0;
  if(o.refinement_band > 0)
  {
    // (the edge costs are prepare_boundary_cache()'s)
    // a label of the last call in today's numbering (-1: that tooth is gone)
    const auto renumbered = [&](int l) {
      if(l == 0)
        return 0;
      const long t = new_of[std::size_t(l - 1)];
      return t < 0 ? -1 : int(t) + 1;
    };
    const std::vector<std::vector<std::size_t> > phases = refinement_phases(boundaries, members, C.centroid, o);
    Workspaces<Refinement_workspace> work;
    // on at most as many threads as 256 MB of workspaces allow (6 at 1.6M faces, at least 2):
    // each is as large as the mesh
    const std::size_t workspace_bytes = 24 * nf + 4 * nv + 1;
    const std::size_t max_threads = (std::max)(std::size_t(2), (std::size_t(256) << 20) / workspace_bytes);
    std::size_t generation = 0;
    for(const std::vector<std::size_t>& phase : phases)
    {
      ++generation;
      std::vector<std::size_t> computed;
      // whether each tooth of the phase is replayed: what its refinement read is the same. The
      // checks only read (the labels change after the phase), each tooth's on its own, so they
      // run at the same time when parallel: after a correction they are most of the phase's work
      // (every tooth's band, faces and field are compared)
      std::vector<char> replayable(phase.size(), 0);
      parallel_for_index(phase.size(), o.parallel, [&](std::size_t k) {
        const std::size_t t = phase[k];
        const Tooth_boundary& b = boundaries[t];
        bool replay = C.refined && old_of[t] >= 0 && std::size_t(old_of[t]) < C.refinements.size();
        if(replay)
        {
          const Boundary_cache::Refinement& r = C.refinements[std::size_t(old_of[t])];
          replay = r.level == b.level && r.side == side[t] && r.seeds == seeds[t] &&
                   r.own_faces == faces_of[t + 1] && !r.labels.empty();
          for(std::size_t i = 0; replay && i < r.labels.size(); ++i)
            replay = face_label[r.labels[i].first] == renumbered(r.labels[i].second);
          // the field moved by at most the tolerance, and by less than every band test's margin
          // (a face's value is the mean of its corners', so it moved by at most as much)
          double moved = 0;
          for(std::size_t i = 0; replay && i < r.field.size(); ++i)
          {
            moved = (std::max)(moved, std::abs(field[r.field[i].first] - r.field[i].second));
            replay = moved <= C.refinement_tolerance;
          }
          replay = replay && moved + 1e-12 < r.band_margin;
          for(std::size_t i = 0; replay && i < r.seed_code.size(); ++i)
            replay = face_seed_code(C.corner_vertex, seed_owner, r.seed_code[i].first, t) == r.seed_code[i].second;
          for(std::size_t i = 0; replay && i < r.writes.size(); ++i)
            replay = renumbered(r.writes[i].second) >= 0;
        }
        replayable[k] = replay ? 1 : 0;
      });
      for(std::size_t k = 0; k < phase.size(); ++k)
      {
        const std::size_t t = phase[k];
        const Tooth_boundary& b = boundaries[t];
        if(replayable[k])
        {
          // the record, in today's numbering (the field it holds stays that of its computation)
          Boundary_cache::Refinement& r = C.refinements[std::size_t(old_of[t])];
          for(auto& x : r.labels)
            x.second = renumbered(x.second);
          for(auto& x : r.writes)
            x.second = renumbered(x.second);
          refinements[t] = std::move(r);
        }
        else
        {
          Boundary_cache::Refinement& r = refinements[t];
          r.seeds = seeds[t];
          r.side = side[t];
          r.level = b.level;
          computed.push_back(t);
        }
      }
      work.for_index(computed.size(), o.parallel, [&](std::size_t i, Refinement_workspace& w) {
        const std::size_t t = computed[i];
        if(w.label_generation != generation)
        {
          w.label = face_label;
          w.label_generation = generation;
        }
        refine_tooth(mesh, field, t, seed_owner, side[t], boundaries[t].level, C, o, w.label, members[t + 1],
                     faces_of[t + 1], w, refinements[t]);
      }, max_threads);
      C.computed_refinements += computed.size();
      // the phase's changes, in tooth order
      for(std::size_t t : phase)
        for(const auto& x : refinements[t].writes)
        {
          const int l = x.second;
          --faces_of[std::size_t(face_label[x.first])];
          face_label[x.first] = l;
          ++faces_of[std::size_t(l)];
          if(l > 0)
            members[std::size_t(l)].push_back(x.first);
        }
    }
  }
  C.families = std::move(families);
  C.refinements = std::move(refinements);
  C.refined = o.refinement_band > 0;
  // a tooth left without a face (a seed patch of one vertex on a coarse mesh, or a region that
  // the refinement gave away) takes the gingiva faces around its seeds, as a seed-patch fallback
  for(std::size_t t = 0; t < T; ++t)
    if(faces_of[t + 1] == 0)
    {
      Tooth_boundary& b = boundaries[t];
      b.method = "seeds";
      b.chosen = -1;
      b.level_loops.clear();
      for(std::size_t v : seeds[t])
        for(Face f : CGAL::faces_around_target(mesh.halfedge(Vertex(static_cast<Mesh::size_type>(v))), mesh))
          if(f != Mesh::null_face() && face_label[f] == 0)
            face_label[f] = int(t) + 1;
    }
  for(auto& m : members)
    m.clear();
  for(Face f : mesh.faces())
    if(face_label[f] > 0)
    {
      boundaries[std::size_t(face_label[f] - 1)].area += C.face_area[f];
      members[std::size_t(face_label[f])].push_back(std::size_t(f));
    }
  parallel_for_index(T, o.parallel, [&](std::size_t t) {
    boundaries[t].loops = o.refinement_band > 0 ? label_loops(mesh, face_label, int(t) + 1, members[t + 1])
                                                : boundaries[t].level_loops;
  });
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
