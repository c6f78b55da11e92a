// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_TOOTH_MESHES_H
#define CGAL_DENTAL_SEGMENTATION_TOOTH_MESHES_H

/// \file tooth_meshes.h
/// One closed mesh per tooth of a segmented scan.

#include <CGAL/Dental_segmentation/internal/tooth_meshes_core.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief cuts each tooth of a segmented scan out as a mesh of its own and closes it.

  For each label l >= 1 present in `face_label_map`, the faces labelled l are copied (welded,
  oriented and made manifold with `IO::repair_triangle_soup()`), only their largest connected part
  is kept, and every border cycle (the open side of the crown where it met the gingiva or its
  neighbours, and any hole of the scan) is filled with
  `CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole()`, so that the patch is refined
  to the density around it and faired (smooth, C1) where the fairing system can be solved.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \tparam FaceLabelMap a readable property map from faces to `int` (0 = gingiva, 1..K = teeth),
          e.g. the one `segment_teeth()` wrote
  \param mesh the scan
  \param face_label_map the labels
  \param np optional named parameters:

  \cgalNamedParamsBegin
    \cgalParamNBegin{fair_holes}
      \cgalParamDescription{fair the patches; with `false` they are only triangulated and refined
        (`triangulate_and_refine_hole()`), which is faster}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns one `Tooth_mesh` per tooth label, in increasing order of label
  \throws Parameter_error when a face is not a triangle
*/
template <typename TriangleMesh, typename FaceLabelMap, typename NamedParameters = parameters::Default_named_parameters>
std::vector<Tooth_mesh> extract_tooth_meshes(const TriangleMesh& mesh, const FaceLabelMap& face_label_map,
                                             const NamedParameters& np = parameters::default_values())
{
  const bool fair = parameters::choose_parameter(parameters::get_parameter(np, internal_np::fair_holes), true);
  const IO::Triangle_soup soup = IO::triangle_soup_of_mesh(mesh);
  std::vector<int> labels;
  labels.reserve(soup.triangles.size());
  for(auto f : faces(mesh))
    labels.push_back(int(get(face_label_map, f)));
  return internal::tooth_meshes_core(soup, labels, fair);
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_TOOTH_MESHES_H
