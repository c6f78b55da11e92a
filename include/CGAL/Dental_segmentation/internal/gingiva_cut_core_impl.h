// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_IMPL_H

#include <CGAL/Dental_segmentation/internal/gingiva_cut_core.h>
#include <CGAL/Dental_segmentation/internal/curvature.h>
#include <CGAL/Dental_segmentation/internal/level_sets.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>
#include <CGAL/Dental_segmentation/Error.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <iostream>
#include <map>
#include <unordered_map>

namespace CGAL {
namespace Dental_segmentation {

CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
Gingiva_cut::labels_on_input_faces(const std::vector<int>& labels_on_kept_faces) const
{
  if(labels_on_kept_faces.size() != mesh.number_of_faces())
    throw Parameter_error("Gingiva_cut::labels_on_input_faces: one label per face of the kept mesh is needed");
  // per input face: kept area by label
  std::vector<int> out(number_of_input_faces, 0);
  std::vector<double> best(number_of_input_faces, 0.);
  std::unordered_map<std::size_t, std::map<int, double> > split; // input faces with several kept faces
  std::vector<unsigned char> count(number_of_input_faces, 0);
  for(Mesh::Face_index f : mesh.faces())
    if(count[input_face[f]] < 2)
      ++count[input_face[f]];
  for(Mesh::Face_index f : mesh.faces())
  {
    const std::size_t i = input_face[f];
    if(count[i] == 1)
      out[i] = labels_on_kept_faces[f];
    else
      split[i][labels_on_kept_faces[f]] += CGAL::Polygon_mesh_processing::face_area(f, mesh);
  }
  for(const auto& s : split)
    for(const auto& la : s.second)
      if(la.second > best[s.first])
      {
        best[s.first] = la.second;
        out[s.first] = la.first;
      }
  return out;
}

namespace internal {
namespace gingiva {

typedef Gingiva_cut::Mesh Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;

// border cycles: each as its halfedges
inline std::vector<std::vector<halfedge_descriptor> > border_cycles(const Mesh& m)
{
  std::vector<std::vector<halfedge_descriptor> > cycles;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  for(halfedge_descriptor h : m.halfedges())
  {
    if(seen[h] || !m.is_border(h))
      continue;
    std::vector<halfedge_descriptor> cycle;
    halfedge_descriptor g = h;
    do
    {
      seen[g] = 1;
      cycle.push_back(g);
      g = m.next(g);
    } while(g != h && !seen[g]);
    cycles.push_back(cycle);
  }
  return cycles;
}

// twice the area of face f times its unit normal, by the face's orientation
inline Epick::Vector_3 face_area_vector(face_descriptor f, const Mesh& m)
{
  const halfedge_descriptor hd = m.halfedge(f);
  const auto& a = m.point(m.source(hd));
  return CGAL::cross_product(m.point(m.target(hd)) - a, m.point(m.target(m.next(hd))) - a);
}

inline double cycle_length(const Mesh& m, const std::vector<halfedge_descriptor>& cycle)
{
  double l = 0;
  for(halfedge_descriptor h : cycle)
    l += std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
  return l;
}

} // namespace gingiva

CGAL_DENTAL_SEGMENTATION_DECL void cut_gingiva_core(Gingiva_cut& cut, const Occlusal_frame& frame,
                                                    const Gingiva_cut_options& o)
{
  using namespace gingiva;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!(o.step >= 0.05) || !(o.energy_threshold > 0 && o.energy_threshold <= 1) || !(o.margin >= 0) ||
     !(o.minimum_loop_length >= 0) || o.curvature_rings < 1 || o.curvature_rings > 4)
    throw Parameter_error("cut_gingiva: need cut_step >= 0.05, 0 < cut_energy_threshold <= 1, cut_margin >= 0, "
                          "minimum_loop_length >= 0 and 1 <= curvature_rings <= 4");
  Mesh& m = cut.mesh;
  if(m.number_of_faces() == 0)
    throw Input_error("cut_gingiva: the mesh has no faces");
  if(cut.input_face.size() != m.number_of_faces() || cut.input_vertex.size() != m.number_of_vertices())
    throw Parameter_error("cut_gingiva: one input face and vertex per face and vertex of the copy are needed");
  CGAL::Real_timer timer;
  timer.start();
  const Epick::Vector_3 up = frame.up;
  // heights above the occlusal plane, and each face's range
  std::vector<double> h(m.number_of_vertices());
  double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
  for(vertex_descriptor v : m.vertices())
  {
    h[v] = frame.height(m.point(v));
    hmin = std::min(hmin, h[v]);
    hmax = std::max(hmax, h[v]);
  }
  const auto height = CGAL::make_property_map(h);
  // the planes c_k = -k step above the lowest point, and for each the faces it crosses: those whose
  // lowest corner is below c_k and whose highest is at or above it, in the order of their lowest
  // corner (one pass over the faces; a face spans few planes)
  // (at most 150 mm down: a dental model is far less deep, and a stray point far below, on debris
  // that detection left out, must not make the sweep endless)
  std::size_t levels = 0;
  const double sweep_floor = std::max(hmin, -150.);
  while(-double(levels) * o.step > sweep_floor)
    ++levels;
  std::vector<std::vector<std::pair<double, face_descriptor> > > crossing(levels);
  for(face_descriptor f : m.faces())
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for(vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
    {
      lo = std::min(lo, h[v]);
      hi = std::max(hi, h[v]);
    }
    // the range of k, one wider on each side than rounding could need; the test below is exact
    const double k_lo = std::floor(-hi / o.step) - 1, k_hi = std::ceil(-lo / o.step) + 1;
    for(double kd = std::max(0., k_lo); kd <= k_hi && kd < double(levels); kd += 1)
    {
      const double c = -kd * o.step;
      if(lo < c && hi >= c)
        crossing[std::size_t(kd)].push_back({lo, f});
    }
  }
  // outward normals: the side the occlusal direction points to, over the whole scan
  Epick::Vector_3 area_vector(0, 0, 0);
  for(face_descriptor f : m.faces())
    area_vector = area_vector + face_area_vector(f, m);
  const double orientation = area_vector * up >= 0 ? 1. : -1.;
  // the sweep, in three passes whose results do not depend on their order (each plane, and each
  // vertex, on its own; in parallel when asked): (1) each plane's section curves, and where the
  // energy samples the curvature; (2) the curvature at each vertex those samples need, once; (3)
  // each plane's energy, its samples summed in order
  struct Sample
  {
    vertex_descriptor a, b;
    double t;
  };
  cut.planes.assign(levels, Sweep_plane());
  std::vector<std::vector<Sample> > samples(levels);
  parallel_for_index(levels, o.parallel, [&](std::size_t k) {
    const double c = -double(k) * o.step;
    std::sort(crossing[k].begin(), crossing[k].end());
    std::vector<face_descriptor> candidates;
    candidates.reserve(crossing[k].size());
    for(const auto& lf : crossing[k])
      candidates.push_back(lf.second);
    std::vector<std::pair<double, face_descriptor> >().swap(crossing[k]);
    const auto curves = trace_level_set(m, height, c, candidates);
    Sweep_plane& plane = cut.planes[k];
    plane.height = c;
    std::vector<std::size_t> kept;
    std::vector<std::vector<Epick::Point_3> > kept_points; // the points of each kept curve
    for(std::size_t i = 0; i < curves.size(); ++i)
    {
      auto points = level_curve_points(curves[i], m, m.points(), height, c);
      double length = 0;
      for(std::size_t j = 1; j < points.size(); ++j)
        length += std::sqrt(CGAL::squared_distance(points[j - 1], points[j]));
      if(curves[i].closed && points.size() > 1)
        length += std::sqrt(CGAL::squared_distance(points.back(), points.front()));
      if(length < o.minimum_loop_length)
        continue;
      kept.push_back(i);
      kept_points.push_back(std::move(points));
      ++(curves[i].closed ? plane.closed_loops : plane.open_curves);
    }
    plane.admissible = (plane.closed_loops == 1 && plane.open_curves == 0) ||
                       (plane.closed_loops == 0 && plane.open_curves > 0);
    if(!plane.admissible)
      return;
    // the section's points, one every `sample_spacing` mm of arc length (the energy then does not
    // depend on the mesh's resolution, and costs a few jet fits per mm of section)
    for(std::size_t q = 0; q < kept.size(); ++q)
    {
      const auto& crossings = curves[kept[q]].crossings;
      const auto& points = kept_points[q];
      double since = o.sample_spacing;
      for(std::size_t j = 0; j < crossings.size(); ++j)
      {
        if(j > 0)
          since += std::sqrt(CGAL::squared_distance(points[j], points[j - 1]));
        if(since < o.sample_spacing)
          continue;
        since = 0;
        const halfedge_descriptor hd = crossings[j];
        samples[k].push_back({m.source(hd), m.target(hd), crossing_parameter(hd, m, height, c)});
      }
    }
  });
  // the vertices whose curvature the samples need, each once
  std::vector<char> needed(m.number_of_vertices(), 0);
  std::vector<vertex_descriptor> needed_vertices;
  for(const auto& plane_samples : samples)
    for(const Sample& x : plane_samples)
      for(vertex_descriptor v : {x.a, x.b})
        if(!needed[v])
        {
          needed[v] = 1;
          needed_vertices.push_back(v);
        }
  CGAL::Real_timer curvature_timer;
  curvature_timer.start();
  struct Ring_marks
  {
    std::vector<int> mark;
    int stamp = 0;
  };
  const std::size_t nv = m.number_of_vertices();
  std::vector<double> kmin(nv, 0.);
  parallel_for_index_with<Ring_marks>(needed_vertices.size(), o.parallel, [&](std::size_t i, Ring_marks& w) {
    if(w.mark.size() != nv)
      w.mark.assign(nv, -1);
    const vertex_descriptor v = needed_vertices[i];
    Epick::Vector_3 n(0, 0, 0);
    for(face_descriptor f : CGAL::faces_around_target(m.halfedge(v), m))
      if(f != Mesh::null_face())
        n = n + face_area_vector(f, m);
    auto mark = CGAL::make_property_map(w.mark);
    kmin[v] = minimum_curvature_at(v, m, m.points(), o.curvature_rings, orientation * n, mark, ++w.stamp);
  });
  const double curvature_seconds = curvature_timer.time();
  for(std::size_t k = 0; k < levels; ++k)
  {
    Sweep_plane& plane = cut.planes[k];
    if(!plane.admissible)
      continue;
    double s1 = 0, s2 = 0, n = 0;
    for(const Sample& x : samples[k])
    {
      const double kv = (1 - x.t) * kmin[x.a] + x.t * kmin[x.b];
      s1 += kv;
      s2 += kv * kv;
      n += 1;
    }
    plane.energy = n > 1 ? std::max(0., (s2 - s1 * s1 / n) / (n - 1)) : 0.;
  }
  // normalise over the admissible planes and choose
  double emin = std::numeric_limits<double>::infinity(), emax = -emin;
  std::vector<std::size_t> admissible;
  std::size_t closed_style = 0;
  for(std::size_t i = 0; i < cut.planes.size(); ++i)
    if(cut.planes[i].admissible)
    {
      admissible.push_back(i);
      emin = std::min(emin, cut.planes[i].energy);
      emax = std::max(emax, cut.planes[i].energy);
      closed_style += cut.planes[i].closed_loops;
    }
  for(std::size_t i : admissible)
    cut.planes[i].normalised_energy = emax > emin ? (cut.planes[i].energy - emin) / (emax - emin) : 0.;
  cut.open_scan = closed_style * 2 < admissible.size();
  cut.time_curvature = curvature_seconds;
  cut.time_sweep = timer.time() - curvature_seconds;
  timer.reset();

  // the scan's rim on the input: border loops of minimum_rim_length or more
  auto collect_rim = [&](const std::vector<char>* exclude) {
    std::vector<vertex_descriptor> rim;
    for(const auto& cycle : border_cycles(m))
    {
      bool touches_cut = false;
      if(exclude)
        for(halfedge_descriptor hd : cycle)
          touches_cut = touches_cut || (*exclude)[m.target(hd)];
      if(!touches_cut && cycle_length(m, cycle) < o.minimum_rim_length)
        continue;
      for(halfedge_descriptor hd : cycle)
        if(!exclude || !(*exclude)[m.target(hd)])
          rim.push_back(m.target(hd));
    }
    std::sort(rim.begin(), rim.end());
    rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
    return rim;
  };
  // the documented fallback: nothing clipped, the scan's rim as the 0.5 set, and why
  auto leave_unclipped = [&](const std::string& why) {
    cut.clipped = false;
    cut.method = "none";
    cut.message = why + ": nothing is clipped, and the scan's rim is the 0.5 set";
    cut.rim_vertices = collect_rim(nullptr);
    cut.time_clip = timer.time();
    if(o.verbose)
      std::cerr << "gingiva cut: " << cut.message << "\n";
  };

  if(admissible.empty())
  {
    leave_unclipped("no plane of the sweep cuts the scan in one loop");
    return;
  }
  std::size_t chosen = admissible.back();
  cut.method = "last plane";
  for(std::size_t a = 0; a < admissible.size(); ++a)
  {
    const double e = cut.planes[admissible[a]].normalised_energy;
    const bool stops = a + 1 == admissible.size() || cut.planes[admissible[a + 1]].normalised_energy >= e;
    if(e < o.energy_threshold && stops)
    {
      chosen = admissible[a];
      cut.method = "energy";
      break;
    }
  }
  cut.chosen_plane = chosen;
  cut.cut_height = std::min(cut.planes[chosen].height - o.margin, -o.minimum_depth);
  if(cut.cut_height <= hmin + o.step)
  {
    leave_unclipped("the scan ends less than cut_step below the cut plane (" + std::to_string(cut.cut_height) +
                    " mm)");
    return;
  }

  // the cut: the mesh is split along the plane (the level set of the height, see
  // split_along_level()) and the faces below it are removed. PMP::clip() did this before; on scan
  // data it crashed on zero-area and needle triangles on the plane, ran for minutes on coincident
  // faces and crashed on faces crossing each other there (found by fuzzing), and it took half of
  // the whole segmentation's time. The split uses no predicate, so none of this can happen.
  {
    const double c = cut.cut_height;
    auto origin = m.add_property_map<face_descriptor, std::size_t>("f:ds_input_face", 0).first;
    for(face_descriptor f : m.faces())
      origin[f] = cut.input_face[f];
    auto vertex_origin =
        m.add_property_map<vertex_descriptor, std::size_t>("v:ds_input_vertex", Gingiva_cut::no_input_vertex).first;
    for(vertex_descriptor v : m.vertices())
      vertex_origin[v] = cut.input_vertex[v];
    std::vector<double> x(h);
    split_along_level(m, x, c, [&](face_descriptor g, face_descriptor f) { origin[g] = origin[f]; }, true);
    std::vector<face_descriptor> below;
    for(face_descriptor f : m.faces())
    {
      bool above = false;
      for(vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
        above = above || x[v] > c;
      if(!above)
        below.push_back(f);
    }
    for(face_descriptor f : below)
      CGAL::Euler::remove_face(m.halfedge(f), m);
  }
  auto origin = m.property_map<face_descriptor, std::size_t>("f:ds_input_face").first;
  // keep the pieces with at least 1 % of the largest one's faces
  auto component = m.add_property_map<face_descriptor, std::size_t>("f:ds_component", 0).first;
  const std::size_t nc = PMP::connected_components(m, component);
  std::vector<std::size_t> size(nc, 0);
  for(face_descriptor f : m.faces())
    ++size[component[f]];
  const std::size_t largest = size.empty() ? 0 : *std::max_element(size.begin(), size.end());
  std::vector<face_descriptor> small;
  for(face_descriptor f : m.faces())
    if(100 * size[component[f]] < largest)
      small.push_back(f);
  for(face_descriptor f : small)
    CGAL::Euler::remove_face(m.halfedge(f), m);
  m.remove_property_map(component);
  // isolated vertices the clip or the removal leave
  for(vertex_descriptor v : m.vertices())
    if(m.halfedge(v) == Mesh::null_halfedge())
      m.remove_vertex(v);
  m.collect_garbage();
  cut.input_face.resize(m.number_of_faces());
  for(face_descriptor f : m.faces())
    cut.input_face[f] = origin[f];
  m.remove_property_map(origin);
  auto vertex_origin = m.property_map<vertex_descriptor, std::size_t>("v:ds_input_vertex").first;
  cut.input_vertex.resize(m.number_of_vertices());
  for(vertex_descriptor v : m.vertices())
    cut.input_vertex[v] = vertex_origin[v];
  m.remove_property_map(vertex_origin);
  cut.clipped = true;
  // the constraints: border vertices on the plane, then the rest of the rim
  const double scale = std::max(1., std::max(std::abs(hmin), std::abs(hmax)));
  std::vector<char> on_cut(m.number_of_vertices(), 0);
  for(vertex_descriptor v : m.vertices())
    if(m.is_border(v) && std::abs(frame.height(m.point(v)) - cut.cut_height) <= 1e-7 * scale)
    {
      on_cut[v] = 1;
      cut.cut_vertices.push_back(v);
    }
  cut.rim_vertices = collect_rim(&on_cut);
  cut.time_clip = timer.time();
  if(o.verbose)
  {
    std::cerr << "gingiva cut: " << cut.planes.size() << " planes, " << admissible.size() << " admissible ("
              << (cut.open_scan ? "open scan" : "one closed loop") << "), chose " << cut.planes[chosen].height
              << " mm (" << cut.method << ", normalised energy " << cut.planes[chosen].normalised_energy << ")";
    if(o.margin > 0)
      std::cerr << ", cut at " << cut.cut_height << " mm";
    std::cerr << "; kept " << m.number_of_faces() << " faces, " << cut.cut_vertices.size() << " cut and "
              << cut.rim_vertices.size() << " rim vertices at 0.5; " << 1000 * cut.time_sweep << " ms sweep, "
              << 1000 * cut.time_curvature << " ms curvature, " << 1000 * cut.time_clip << " ms clip\n";
  }
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_IMPL_H
