// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_FRONT_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_FRONT_H

// The template side of steps 1 and 2: a FaceListGraph and its point map to the core's arrays,
// named parameters to the core's options, and the core's vertex indices back to descriptors.

#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>
#include <CGAL/Dental_segmentation/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/pending/disjoint_sets.hpp>

#include <cmath>

#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// the mesh as arrays, with the vertex of each index and the index of each vertex
template <typename TriangleMesh>
struct Mesh_arrays
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Surface_arrays arrays;
  std::vector<vertex_descriptor> vertex_of;     // by array index
  std::vector<std::size_t> index_of;            // by the mesh's vertex index; npos when left out
  std::size_t left_out_faces = 0;               // faces of parts under 2 % of the largest one (debris)
};

// Leaves out of `m` the connected parts (faces sharing a vertex) smaller than 2 % of the largest
// one's area: scan debris and floating pieces would otherwise take part in the frame, the features
// and the arch.
template <typename TriangleMesh>
void leave_out_small_parts(Mesh_arrays<TriangleMesh>& m)
{
  auto& a = m.arrays;
  const std::size_t n = a.points.size();
  boost::disjoint_sets_with_storage<> sets(n);
  for(const auto& t : a.triangles)
  {
    sets.union_set(t[0], t[1]);
    sets.union_set(t[0], t[2]);
  }
  const auto find = [&sets](std::size_t x) { return std::size_t(sets.find_set(x)); };
  std::vector<double> area(n, 0.);
  const auto point = [&a](std::size_t i) { return Epick::Point_3(a.points[i][0], a.points[i][1], a.points[i][2]); };
  for(const auto& t : a.triangles)
  {
    const double x = CGAL::approximate_sqrt(CGAL::squared_area(point(t[0]), point(t[1]), point(t[2])));
    area[find(t[0])] += std::isfinite(x) ? x : 0.;
  }
  // the parts of at least 2 % of the largest one's area: a tooth scanned apart from the arch is
  // 5 % or more (measured on the real scans), debris far less
  double largest = 0, second = 0;
  std::size_t parts = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(find(i) == i && area[i] > 0)
    {
      ++parts;
      second = (std::max)(second, (std::min)(largest, area[i]));
      largest = (std::max)(largest, area[i]);
    }
  // two parts of similar size: both jaws in one file (the real scans' second part is at most 5 %)
  if(largest > 0 && second >= 0.4 * largest)
    throw Input_error("tooth detection: the scan has two large separate parts (" + std::to_string(int(largest)) +
                      " and " + std::to_string(int(second)) +
                      " mm2): both jaws in one file? Segment each jaw on its own (split them with "
                      "CGAL::Polygon_mesh_processing::split_connected_components())");
  m.index_of.assign(n, std::size_t(-1));
  const auto kept_part = [&](std::size_t v) { return area[find(v)] >= 0.02 * largest; };
  std::size_t kept_parts = 0;
  for(std::size_t i = 0; i < n; ++i)
    kept_parts += find(i) == i && area[i] > 0 && kept_part(i) ? 1 : 0;
  if(parts == kept_parts)
  {
    for(std::size_t i = 0; i < n; ++i)
      m.index_of[i] = i;
    return;
  }
  Surface_arrays kept;
  std::vector<typename Mesh_arrays<TriangleMesh>::vertex_descriptor> vertex_of;
  {
    // reserved whole (grown by doubling, they held 75 MB to spare at 1.6M faces)
    std::size_t kept_vertices = 0, kept_triangles = 0;
    for(std::size_t i = 0; i < n; ++i)
      kept_vertices += kept_part(i) ? 1 : 0;
    for(const auto& t : a.triangles)
      kept_triangles += kept_part(t[0]) ? 1 : 0;
    kept.points.reserve(kept_vertices);
    vertex_of.reserve(kept_vertices);
    kept.triangles.reserve(kept_triangles);
  }
  for(std::size_t i = 0; i < n; ++i)
    if(kept_part(i))
    {
      m.index_of[i] = kept.points.size();
      kept.points.push_back(a.points[i]);
      vertex_of.push_back(m.vertex_of[i]);
    }
  for(const auto& t : a.triangles)
    if(kept_part(t[0]))
      kept.triangles.push_back({{m.index_of[t[0]], m.index_of[t[1]], m.index_of[t[2]]}});
    else
      ++m.left_out_faces;
  a = std::move(kept);
  m.vertex_of = std::move(vertex_of);
}

template <typename TriangleMesh, typename NamedParameters>
Mesh_arrays<TriangleMesh> mesh_arrays(const TriangleMesh& mesh, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  Mesh_arrays<TriangleMesh> m;
  m.vertex_of.resize(num_vertices(mesh));
  m.arrays.points.resize(num_vertices(mesh));
  for(auto v : vertices(mesh))
  {
    const std::size_t i = get(vim, v);
    const auto& p = get(vpm, v);
    m.vertex_of[i] = v;
    m.arrays.points[i] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  m.arrays.triangles.reserve(num_faces(mesh));
  for(auto f : faces(mesh))
  {
    std::array<std::size_t, 3> t{{0, 0, 0}};
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
    {
      if(k >= 3)
        throw Input_error("tooth detection: the mesh has a face that is not a triangle");
      t[k++] = get(vim, v);
    }
    if(k != 3)
      throw Input_error("tooth detection: the mesh has a face that is not a triangle");
    m.arrays.triangles.push_back(t);
  }
  leave_out_small_parts(m);
  return m;
}

template <typename NamedParameters>
Detection_options detection_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  Detection_options o;
  if(!is_default_parameter<NamedParameters, internal_np::up_direction_t>::value)
  {
    const auto u = choose_parameter(get_parameter(np, internal_np::up_direction), Epick::Vector_3(0, 0, 1));
    o.has_up_hint = true;
    o.up_hint = {{CGAL::to_double(u.x()), CGAL::to_double(u.y()), CGAL::to_double(u.z())}};
  }
  if(!is_default_parameter<NamedParameters, internal_np::jaw_t>::value)
  {
    o.has_jaw_hint = true;
    o.jaw_hint = choose_parameter(get_parameter(np, internal_np::jaw), Jaw::LOWER);
  }
  o.feature_radius = choose_parameter(get_parameter(np, internal_np::feature_radius), o.feature_radius);
  o.feature_depth = choose_parameter(get_parameter(np, internal_np::feature_depth), o.feature_depth);
  o.feature_sharpness = choose_parameter(get_parameter(np, internal_np::feature_sharpness), o.feature_sharpness);
  o.feature_rim_margin = choose_parameter(get_parameter(np, internal_np::feature_rim_margin), o.feature_rim_margin);
  o.seed_radius = choose_parameter(get_parameter(np, internal_np::seed_radius), o.seed_radius);
  o.seed_depth = choose_parameter(get_parameter(np, internal_np::seed_depth), o.seed_depth);
  o.seed_saddle_depth = choose_parameter(get_parameter(np, internal_np::seed_saddle_depth), o.seed_saddle_depth);
  o.arch_smoothing = choose_parameter(get_parameter(np, internal_np::arch_smoothing), o.arch_smoothing);
  o.spoke_half_length = choose_parameter(get_parameter(np, internal_np::spoke_half_length), o.spoke_half_length);
  o.spoke_spacing = choose_parameter(get_parameter(np, internal_np::spoke_spacing), o.spoke_spacing);
  o.spoke_rotations = choose_parameter(get_parameter(np, internal_np::spoke_rotations), o.spoke_rotations);
  o.spoke_angle_step = choose_parameter(get_parameter(np, internal_np::spoke_angle_step), o.spoke_angle_step);
  o.spoke_width_weight = choose_parameter(get_parameter(np, internal_np::spoke_width_weight), o.spoke_width_weight);
  // the arch model: all its terms at once (for experiments), then the documented ones
  o.arch_model = choose_parameter(get_parameter(np, internal_np::arch_model_options), o.arch_model);
  o.arch_model.evidence_half =
      choose_parameter(get_parameter(np, internal_np::interstice_prominence), o.arch_model.evidence_half);
  o.arch_model.missing_cost = choose_parameter(get_parameter(np, internal_np::missing_tooth_cost), o.arch_model.missing_cost);
  o.arch_model.width_measurement =
      choose_parameter(get_parameter(np, internal_np::crown_width_tolerance), o.arch_model.width_measurement);
  o.verbose = choose_parameter(get_parameter(np, internal_np::verbose), o.verbose);
  return o;
}

template <typename Descriptor>
Tooth_feature<Descriptor> to_descriptor(const Tooth_feature<std::size_t>& f, const std::vector<Descriptor>& vertex_of)
{
  Tooth_feature<Descriptor> r;
  r.vertex = vertex_of[f.vertex];
  r.point = f.point;
  r.height = f.height;
  r.sharpness = f.sharpness;
  return r;
}

template <typename Descriptor>
std::vector<Tooth_feature<Descriptor> > to_descriptors(const std::vector<Tooth_feature<std::size_t> >& in,
                                                       const std::vector<Descriptor>& vertex_of)
{
  std::vector<Tooth_feature<Descriptor> > out;
  for(const auto& f : in)
    out.push_back(to_descriptor(f, vertex_of));
  return out;
}

// the features by array index of `m` (features on a part that `m` left out are dropped)
template <typename TriangleMesh, typename Descriptor>
std::vector<Tooth_feature<std::size_t> > to_indices(const TriangleMesh& mesh, const Mesh_arrays<TriangleMesh>& m,
                                                    const std::vector<Tooth_feature<Descriptor> >& in)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  std::vector<Tooth_feature<std::size_t> > out;
  for(const auto& f : in)
  {
    const std::size_t i = m.index_of[get(vim, f.vertex)];
    if(i == std::size_t(-1))
      continue;
    Tooth_feature<std::size_t> r;
    r.vertex = i;
    r.point = f.point;
    r.height = f.height;
    r.sharpness = f.sharpness;
    out.push_back(r);
  }
  return out;
}

template <typename Descriptor>
Tooth_seed<Descriptor> to_descriptor(const Tooth_seed<std::size_t>& s, const std::vector<Descriptor>& vertex_of)
{
  Tooth_seed<Descriptor> r;
  for(std::size_t v : s.vertices)
    r.vertices.push_back(vertex_of[v]);
  r.features = to_descriptors(s.features, vertex_of);
  r.order = s.order;
  r.arch_begin = s.arch_begin;
  r.arch_end = s.arch_end;
  r.arch_position = s.arch_position;
  r.tip = s.tip;
  r.tooth_class = s.tooth_class;
  r.fdi = s.fdi;
  r.value = s.value;
  r.confidence = s.confidence;
  r.numbering_confidence = s.numbering_confidence;
  return r;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_FRONT_H
