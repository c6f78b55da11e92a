// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_GINGIVA_CUT_H
#define CGAL_DENTAL_SEGMENTATION_GINGIVA_CUT_H

/// \file gingiva_cut.h
/// Step 3: the plane sweep that cuts most of the gingiva away and gives the 0.5 constraints.

#include <CGAL/Dental_segmentation/internal/gingiva_cut_core.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/Error.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <numeric>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationGingiva
  \brief cuts the gingiva away below a plane parallel to the occlusal plane, chosen by the sweep
  of Liao et al. 2015 (section 3.2), and returns the kept part with a map to the input's faces and
  the vertices that take the value 0.5 in the harmonic field.

  The sweep starts at the occlusal plane of `frame` and moves down in steps of `cut_step`, at most
  150 mm (to the scan's lowest point when that is higher). Each
  plane's section is traced as the level set of the height (curves shorter than
  `minimum_loop_length` are ignored). A plane is *admissible* when its section is one loop: one
  closed loop (a plaster cast, or a scan closed below the plane), or only curves that run from the
  scan's rim to its rim (an open intraoral scan, whose rim interrupts the loop); a plane that cuts
  a crown off as an island of its own is not. The energy of an admissible plane is the sample
  variance of the minimum principal curvature (`CGAL::Monge_via_jet_fitting` on
  `curvature_rings` rings, computed only at the vertices the sections cross) at the section's
  points. The energies are mapped linearly to [0, 1]; the chosen plane is the first one whose
  normalised energy is below `cut_energy_threshold` and does not decrease at the next admissible
  plane, or, when there is none, the lowest admissible plane. The section's points are taken
  1 mm apart along it, so that the energy does not depend on the mesh's resolution. The mesh is
  split along a plane `cut_margin` below the chosen plane, and at least `minimum_cut_depth` below
  the occlusal plane (every edge that crosses it is split where it meets it, and the faces
  through these points), and the faces below it are removed; pieces with less than 1 % of the
  largest piece's faces are removed with them. (`CGAL::Polygon_mesh_processing::clip()` did this
  first; on scan data it crashed on degenerate faces and on faces crossing each other on the
  plane, and ran for minutes on coincident faces. The split uses no predicate, and takes a few
  milliseconds.)

  The 0.5 set is the cut loop's vertices and, on an open scan, the vertices of the scan's rim that
  remain (border loops of 30 mm or more: small holes on the teeth are not rim). When no plane is
  admissible, nothing is clipped, `method` is `"none"`, `message` says so, and the 0.5 set is the
  rim.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \param mesh the scan, in mm
  \param frame its occlusal frame (`compute_occlusal_frame()`)
  \param np optional named parameters among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the points of the mesh's vertices}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type as value type}
      \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{cut_step}
      \cgalParamDescription{the distance d between two planes of the sweep, mm (at least 0.05)}
      \cgalParamType{`double`}
      \cgalParamDefault{1.0 (the paper's)}
    \cgalParamNEnd
    \cgalParamNBegin{cut_energy_threshold}
      \cgalParamDescription{the normalised energy below which a plane can be chosen}
      \cgalParamType{`double`}
      \cgalParamDefault{0.5 (the paper's)}
    \cgalParamNEnd
    \cgalParamNBegin{cut_margin}
      \cgalParamDescription{how far below the chosen plane the mesh is clipped, mm}
      \cgalParamType{`double`}
      \cgalParamDefault{1.0}
    \cgalParamNEnd
    \cgalParamNBegin{minimum_cut_depth}
      \cgalParamDescription{the cut is at least this far below the occlusal plane, mm: an anatomical
        bound (crowns reach 11 to 13 mm below the occlusal plane on the real scans measured) that
        keeps a plane through the cervical parts of the crowns from being chosen on an open scan}
      \cgalParamType{`double`}
      \cgalParamDefault{13.0}
    \cgalParamNEnd
    \cgalParamNBegin{curvature_rings}
      \cgalParamDescription{the neighbourhood of the jet fits, in rings of vertices (1 to 4)}
      \cgalParamType{`int`}
      \cgalParamDefault{2}
    \cgalParamNEnd
    \cgalParamNBegin{minimum_loop_length}
      \cgalParamDescription{section curves shorter than this are ignored (noise, small bumps), mm}
      \cgalParamType{`double`}
      \cgalParamDefault{10.0}
    \cgalParamNEnd
    \cgalParamNBegin{concurrency_tag}
      \cgalParamDescription{whether the sweep's planes and curvatures run in parallel: `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
      `CGAL::Parallel_if_available_tag` (with TBB when the program links with it, through
      `CGAL::TBB_support`); the results are the same}
      \cgalParamType{a tag type}
      \cgalParamDefault{`CGAL::Parallel_if_available_tag`}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{print the sweep's outcome on `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{false}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Input_error when the mesh has no faces or a non-triangle face, or the clip fails.
  \throws Parameter_error when a parameter is out of its range.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Gingiva_cut cut_gingiva(const TriangleMesh& mesh, const Occlusal_frame& frame,
                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  internal::Gingiva_cut_options o;
  o.step = choose_parameter(get_parameter(np, internal_np::cut_step), o.step);
  o.energy_threshold = choose_parameter(get_parameter(np, internal_np::cut_energy_threshold), o.energy_threshold);
  o.margin = choose_parameter(get_parameter(np, internal_np::cut_margin), o.margin);
  o.minimum_depth = choose_parameter(get_parameter(np, internal_np::minimum_cut_depth), o.minimum_depth);
  o.curvature_rings = choose_parameter(get_parameter(np, internal_np::curvature_rings), o.curvature_rings);
  o.minimum_loop_length = choose_parameter(get_parameter(np, internal_np::minimum_loop_length), o.minimum_loop_length);
  o.verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);
  o.parallel = internal::use_parallelism(np);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  if(!CGAL::is_triangle_mesh(mesh))
    throw Input_error("cut_gingiva: the mesh has a face that is not a triangle");
  Gingiva_cut cut;
  // a Surface_mesh of the cut's type with its own points, no removed elements and no isolated
  // vertex: its connectivity and points copied as they are (no other property map), with the same
  // indices, so that face i and vertex v of the copy are the input's
  // (copy_face_graph() below numbers the vertices in the order it meets them, and drops isolated
  // ones: the same surface, but sums over the vertices may round differently)
  bool copied = false;
  if constexpr(std::is_same<TriangleMesh, Gingiva_cut::Mesh>::value &&
               parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value)
  {
    if(!mesh.has_garbage() &&
       std::none_of(mesh.vertices().begin(), mesh.vertices().end(), [&](auto v) { return mesh.is_isolated(v); }))
    {
      cut.mesh = mesh;
      cut.mesh.remove_all_property_maps(); // (CGAL 5.5's Surface_mesh::assign() does not compile)
      cut.number_of_input_faces = mesh.number_of_faces();
      cut.input_face.resize(mesh.number_of_faces());
      std::iota(cut.input_face.begin(), cut.input_face.end(), std::size_t(0));
      cut.input_vertex.resize(mesh.number_of_vertices());
      std::iota(cut.input_vertex.begin(), cut.input_vertex.end(), std::size_t(0));
      copied = true;
    }
  }
  if(!copied)
  {
    // any other mesh: the copy, and for each of its faces the index of its input face (in the
    // order of faces(mesh))
    std::unordered_map<typename GT::face_descriptor, Gingiva_cut::Mesh::Face_index> to_copy;
    std::unordered_map<typename GT::vertex_descriptor, Gingiva_cut::Mesh::Vertex_index> vertex_to_copy;
    CGAL::copy_face_graph(mesh, cut.mesh, CGAL::parameters::vertex_point_map(vpm)
                                              .face_to_face_output_iterator(std::inserter(to_copy, to_copy.end()))
                                              .vertex_to_vertex_output_iterator(
                                                  std::inserter(vertex_to_copy, vertex_to_copy.end())));
    cut.input_face.assign(cut.mesh.number_of_faces(), 0);
    std::size_t i = 0;
    for(auto f : faces(mesh))
      cut.input_face[to_copy.at(f)] = i++;
    cut.input_vertex.assign(cut.mesh.number_of_vertices(), Gingiva_cut::no_input_vertex);
    std::size_t j = 0;
    for(auto v : vertices(mesh))
    {
      const auto it = vertex_to_copy.find(v);
      if(it != vertex_to_copy.end())
        cut.input_vertex[it->second] = j;
      ++j;
    }
    cut.number_of_input_faces = i;
  }
  internal::cut_gingiva_core(cut, frame, o);
  return cut;
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_GINGIVA_CUT_H
