// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_DENTAL_ARCH_H
#define CGAL_DENTAL_SEGMENTATION_DENTAL_ARCH_H

/// \file dental_arch.h
/// Step 2a: the dental arch, its inspection spokes and the interstices between the teeth.

#include <CGAL/Dental_segmentation/internal/tooth_detection_front.h>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief fits the dental arch to the feature points and finds the interstices between the teeth
  with inspection spokes (after Kondo et al. 2004), then orients the arch.

  - **Curve.** The features are ordered along the longest path of their minimum spanning tree in
    the occlusal plane, and a local-linear Gaussian kernel smoother (width `arch_smoothing`; a
    parabola or a line for short partial arches) is fitted to them with robust weights,
    reparametrised by projection five times. The first two passes use a kernel twice as wide: the
    tree's path may end on a last molar's lingual cusps after its buccal ones, which a narrow
    kernel follows into a hook back across the molar; the fine passes start from the wide one's
    order with equal weights. The curve is resampled
    every `spoke_spacing` mm and extended 6 mm past both ends.
  - **Spokes.** At every sample, `spoke_rotations` spokes `spoke_angle_step` degrees apart (around
    the arch's normal) reach `spoke_half_length` mm to both sides. The surface is sampled about
    every 0.3 mm; each spoke records its highest surface point, and the lowest of the rotations is
    the depth graph (`Dental_arch::depth_profile`). Rotating the spokes is what finds the gap
    between two overlapping or rotated teeth.
  - **Interstices** are the graph's minima at least `interstice_prominence` mm lower than its
    maxima within 6 mm on both sides, at least `minimum_tooth_width` apart; a group wider than
    `maximum_tooth_width` (9.8 mm near the arch's apex) is split at its most prominent inner
    minimum, except, at an end of the arch, where the two parts' feature points would be centred
    less than 6 mm apart (closer than two molars can be: they are 8.6 mm wide or more): that group
    is a last molar made wide by the curve's reach past it, and such a split would cut it at its
    fossa. When the jaw turns out to be a lower one and a group near the midline is wider than
    8 mm (lower incisors are 5.4-5.9 mm wide), the arch is fitted again with 8 mm there. A group
    near the apex with no inner minimum that is at least `interstice_step_margin` wider than that
    limit holds two incisors, one lower than the other, whose contact is a step of the depth graph
    rather than a dip: it is split where the graph is most concave (the mean of the graph 1 mm
    before and after minus its value; at least `interstice_step_concavity`), when both parts reach
    higher than `feature_depth` below the occlusal plane. A stretch whose highest
    point is more than `feature_depth` below the occlusal plane is a gap (a missing tooth).
  - **Orientation.** The midline is, among the arch's apex (the point farthest from the chord
    between the outermost teeth), the interstices and the gaps within 9 mm of it (a gap's middle
    and both its ends: a missing central incisor leaves a gap with the midline at one end), the one
    whose FDI numbering of both sides costs least. The jaw is the `jaw` hint if given,
    else a vote of two cues: the width of the teeth next to the midline (upper central incisors
    are about 8.5 mm wide, lower ones about 5.4 mm; threshold 7 mm) and a palate (the share of the
    plan area inside the arch, 8 mm away from it, that the surface covers; threshold 0.35). The
    patient's left follows from the jaw, `up` and the anterior direction.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \param mesh the scan, in mm
  \param frame its occlusal frame
  \param features its feature points, from `detect_tooth_features()`
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the points of the mesh's vertices}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type as value type}
      \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{jaw}
      \cgalParamDescription{a `Jaw`: the jaw, when known}
      \cgalParamType{`CGAL::Dental_segmentation::Jaw`}
      \cgalParamDefault{none: detected}
    \cgalParamNEnd
    \cgalParamNBegin{arch_smoothing}
      \cgalParamDescription{mm: the width (sigma) of the Gaussian kernel of the arch curve's local-linear fit}
      \cgalParamType{`double`}
      \cgalParamDefault{6.0}
    \cgalParamNEnd
    \cgalParamNBegin{spoke_width_weight}
      \cgalParamDescription{the weight of the crown's width along a spoke (within 3 mm of its highest
        point) added to that point's height in the depth graph; 0 gives Kondo's height-only graph}
      \cgalParamType{`double`}
      \cgalParamDefault{0.25}
    \cgalParamNEnd
    \cgalParamNBegin{spoke_spacing}
      \cgalParamDescription{mm between spokes along the arch}
      \cgalParamType{`double`}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{spoke_half_length}
      \cgalParamDescription{mm each spoke reaches on each side of the arch}
      \cgalParamType{`double`}
      \cgalParamDefault{7.0}
    \cgalParamNEnd
    \cgalParamNBegin{spoke_rotations}
      \cgalParamDescription{`int`: spokes tried at each position}
      \cgalParamType{`int`}
      \cgalParamDefault{7}
    \cgalParamNEnd
    \cgalParamNBegin{spoke_angle_step}
      \cgalParamDescription{degrees between the rotated spokes}
      \cgalParamType{`double`}
      \cgalParamDefault{10.0}
    \cgalParamNEnd
    \cgalParamNBegin{interstice_prominence}
      \cgalParamDescription{mm an interstice lies below the crowns on both sides}
      \cgalParamType{`double`}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{minimum_tooth_width}
      \cgalParamDescription{mm between interstices, at least}
      \cgalParamType{`double`}
      \cgalParamDefault{3.5}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_tooth_width}
      \cgalParamDescription{mm: wider groups are split}
      \cgalParamType{`double`}
      \cgalParamDefault{13.0}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_incisor_width}
      \cgalParamDescription{mm: the same limit for the groups within 12 mm of the arch's apex, where
        the widest tooth is an upper central incisor (8.5 mm); the smaller of the two applies there}
      \cgalParamType{`double`}
      \cgalParamDefault{9.8}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_lower_incisor_width}
      \cgalParamDescription{mm: the limit near the apex when the jaw is a lower one (lower incisors
        are 5.4-5.9 mm wide): the arch is fitted again with it when a group there is wider; not
        larger than `maximum_incisor_width` (equal turns the second fit off)}
      \cgalParamType{`double`}
      \cgalParamDefault{8.0}
    \cgalParamNEnd
    \cgalParamNBegin{interstice_step_margin}
      \cgalParamDescription{mm: a group near the apex with no inner minimum, at least this much wider
        than the limit there, is split at its step (two incisors, one lower than the other)}
      \cgalParamType{`double`}
      \cgalParamDefault{1.5}
    \cgalParamNEnd
    \cgalParamNBegin{interstice_step_concavity}
      \cgalParamDescription{mm: the concavity of the depth graph (over 1 mm on both sides) that such
        a step needs, at least}
      \cgalParamType{`double`}
      \cgalParamDefault{0.05}
    \cgalParamNEnd
    \cgalParamNBegin{feature_depth}
      \cgalParamDescription{mm below the occlusal plane under which a stretch of the arch is a gap}
      \cgalParamType{`double`}
      \cgalParamDefault{4.0}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Input_error when fewer than two feature points are given (no arch to fit).
  \throws Parameter_error when a parameter is out of range.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Dental_arch fit_dental_arch(
    const TriangleMesh& mesh, const Occlusal_frame& frame,
    const std::vector<Tooth_feature<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> >& features,
    const NamedParameters& np = parameters::default_values())
{
  const auto m = internal::mesh_arrays(mesh, np);
  return internal::fit_dental_arch(internal::prepare_surface(m.arrays), frame, internal::to_indices(mesh, m, features),
                                   internal::detection_options(np));
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_DENTAL_ARCH_H
