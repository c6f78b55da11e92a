// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_OCCLUSAL_FRAME_H
#define CGAL_DENTAL_SEGMENTATION_OCCLUSAL_FRAME_H

/// \file occlusal_frame.h
/// Step 1a: the occlusal direction and plane of a scan in any pose.

#include <CGAL/Dental_segmentation/internal/tooth_detection_front.h>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief computes the occlusal frame of a dental scan in any pose.

  The axis is the normal of the scan's boundary loop (its vector area, the sum of the faces' area-weighted normals) for
  an open scan, or the thinnest principal axis of the surface for a closed one. Its sign puts the
  boundary (or, on a closed model, the large flat base) below. Then the occlusal plane is fitted
  to the cusp tips (the local height maxima within `feature_radius`, down to `feature_depth`
  below the plane) by alternating a least-squares plane and its inliers, twice; its normal
  becomes `up` when the tips spread in two directions.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \param mesh the scan, in mm
  \param np optional named parameters among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the points of the mesh's vertices}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type as value type}
      \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{up_direction}
      \cgalParamDescription{a hint (`Epick::Vector_3`) for the occlusal direction: it chooses the sign,
        and replaces the axis found when the two are more than 45 degrees apart}
      \cgalParamType{`CGAL::Epick::Vector_3`}
      \cgalParamDefault{none: found from the data}
    \cgalParamNEnd
    \cgalParamNBegin{feature_radius}
      \cgalParamDescription{a cusp tip is the highest vertex within this distance, mm}
      \cgalParamType{`double`}
      \cgalParamDefault{2.0}
    \cgalParamNEnd
    \cgalParamNBegin{feature_depth}
      \cgalParamDescription{tips lie at most this far below the occlusal plane, mm}
      \cgalParamType{`double`}
      \cgalParamDefault{4.0}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{print what was found on `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{false}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Input_error when the mesh has no faces, no area, a non-triangle face or a non-finite point.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Occlusal_frame compute_occlusal_frame(const TriangleMesh& mesh,
                                      const NamedParameters& np = parameters::default_values())
{
  const auto m = internal::mesh_arrays(mesh, np);
  const internal::Detection_options o = internal::detection_options(np);
  return internal::compute_occlusal_frame(internal::prepare_surface(m.arrays, o), o);
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_OCCLUSAL_FRAME_H
