// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_TOOTH_FEATURES_H
#define CGAL_DENTAL_SEGMENTATION_TOOTH_FEATURES_H

/// \file tooth_features.h
/// Step 1b: tooth feature points (cusp tips, high points of incisal edges).

#include <CGAL/Dental_segmentation/internal/tooth_detection_front.h>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief detects the tooth feature points of a scan: cusp tips of molars, premolars and canines,
  and the high points of incisal edges.

  A feature is a vertex that is the highest along `frame.up` of the surface within
  `feature_radius` of it, as reached over the surface (a higher vertex within that distance counts
  only when a path of vertices within it leads there: the flank of a neighbouring crown across the
  air, above a crowded lower incisor's edge 1.5 mm away, does not), at least 3 mm from the scan's rim (its border loops of 30 mm or
  more: at the ends of an intraoral arch the scan's edge is often a ridge of gum or cheek as high as
  the crowns; 3 mm rather than 1 mm took the seed vertices on the gingiva of the real scans from 160
  to 130), and at most `feature_depth` below the occlusal plane. The radius is the clustering: each cusp gives one
  point. Height maxima are used rather than curvature maxima because they do not depend on the
  mesh's resolution or noise; curvature enters later, in the field's concavity weights.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \param mesh the scan, in mm
  \param frame its occlusal frame, from `compute_occlusal_frame()`
  \param np optional named parameters: `vertex_point_map`, `feature_radius` (default 2.0 mm),
         `feature_depth` (default 4.0 mm), `verbose`, as in `compute_occlusal_frame()`, and
         `feature_sharpness` (default 0.15 mm): a feature stands at least this much above the mean
         height of the surface within `feature_radius` of it (`Tooth_feature::sharpness`; 0.25 missed
         blunt cusps, and lost or split 22 of the 541 teeth of 40 generated 12k-face jaws, 0.15 none,
         with the same teeth right on the real scans), and
         `feature_rim_margin` (default 3.0 mm): a feature lies at least this far (along the mesh's
         edges) from the rim of an open scan, where cut-off gum and cheek make false maxima
  \returns the features, in no particular order
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
std::vector<Tooth_feature<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> >
detect_tooth_features(const TriangleMesh& mesh, const Occlusal_frame& frame,
                      const NamedParameters& np = parameters::default_values())
{
  const auto m = internal::mesh_arrays(mesh, np);
  const internal::Detection_options o = internal::detection_options(np);
  return internal::to_descriptors(internal::detect_tooth_features(internal::prepare_surface(m.arrays, o), frame, o),
                                  m.vertex_of);
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_TOOTH_FEATURES_H
