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
  std::vector<vertex_descriptor> vertex_of;
};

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
  o.arch_smoothing = choose_parameter(get_parameter(np, internal_np::arch_smoothing), o.arch_smoothing);
  o.spoke_half_length = choose_parameter(get_parameter(np, internal_np::spoke_half_length), o.spoke_half_length);
  o.spoke_spacing = choose_parameter(get_parameter(np, internal_np::spoke_spacing), o.spoke_spacing);
  o.spoke_rotations = choose_parameter(get_parameter(np, internal_np::spoke_rotations), o.spoke_rotations);
  o.spoke_angle_step = choose_parameter(get_parameter(np, internal_np::spoke_angle_step), o.spoke_angle_step);
  o.spoke_width_weight = choose_parameter(get_parameter(np, internal_np::spoke_width_weight), o.spoke_width_weight);
  o.interstice_prominence =
      choose_parameter(get_parameter(np, internal_np::interstice_prominence), o.interstice_prominence);
  o.minimum_tooth_width = choose_parameter(get_parameter(np, internal_np::minimum_tooth_width), o.minimum_tooth_width);
  o.maximum_tooth_width = choose_parameter(get_parameter(np, internal_np::maximum_tooth_width), o.maximum_tooth_width);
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

template <typename TriangleMesh, typename Descriptor>
std::vector<Tooth_feature<std::size_t> > to_indices(const TriangleMesh& mesh,
                                                    const std::vector<Tooth_feature<Descriptor> >& in)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  std::vector<Tooth_feature<std::size_t> > out;
  for(const auto& f : in)
  {
    Tooth_feature<std::size_t> r;
    r.vertex = get(vim, f.vertex);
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
