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
  - **The arch model** (the manual's section "Steps 1-2 as one model of the arch") chooses the
    interstices, the teeth's FDI positions and the jaw together, by one dynamic programme along
    the depth graph. The candidate boundaries are the graph's minima and concave steps and the ends
    of its stretches that reach within `feature_depth` of the occlusal plane. Each stretch between
    two chosen boundaries is a tooth at one of 16 positions (8..1 on one side of the midline, 1..8
    on the other), a gap between two teeth, or tissue before the first tooth or after the last.
    The cost of a labelling is a negative log-likelihood with few terms: each tooth's width
    against the typical mesio-distal crown width of its position and jaw (Wheeler's Dental
    Anatomy) times the patient's tooth size, with the population's spread and
    `crown_width_tolerance`; each candidate's evidence (a minimum's prominence, a step's concavity)
    through a logistic, whose midpoint is `interstice_prominence`, paid when it is chosen as a
    boundary and when it is left inside a tooth; the feature points on each stretch (as many as
    the position's cusps on a tooth, few elsewhere); a crown's top near the occlusal plane and a
    gap's gum below it; a gap as wide as the teeth missing there (or none: a closed space);
    `missing_tooth_cost` per missing position (a third molar's presence costs instead); the
    midline near the middle of the arch. The jaw is the one whose best labelling costs less, a
    palate (the share of the plan area inside the arch, 8 mm away from it, that the surface
    covers) adding evidence for an upper jaw. For that jaw the model then allows crowding: the
    incisors' and canines' widths along the arch times a factor down to 0.74, with a log-normal
    prior (`Dental_arch::anterior_crowding`); crowded teeth stand closer along the arch than
    their crown widths, and without it a narrow crowded incisor or canine was taken for a missing
    one. The result is `Dental_arch::teeth` (each with its
    FDI number), `Dental_arch::interstices` (the teeth's ends at a minimum or step) and the jaw.
  - **Orientation.** The midline lies between the model's two sides; anterior points from the
    middle of the chord between the crowns' ends towards it; the patient's left follows from the
    jaw, `up` and the anterior direction.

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
      \cgalParamDescription{mm: the prominence at which a minimum of the depth graph is as likely an
        interstice as not (the midpoint of the logistic that weighs a minimum's evidence; its
        prominence is how much lower it is than the graph's maxima within 6 mm on both sides)}
      \cgalParamType{`double`}
      \cgalParamDefault{0.25}
    \cgalParamNEnd
    \cgalParamNBegin{missing_tooth_cost}
      \cgalParamDescription{nats: what a missing tooth (positions 1-7) costs the arch model; higher
        values find teeth where the evidence is weak, lower ones accept gaps and closed spaces}
      \cgalParamType{`double`}
      \cgalParamDefault{3.0}
    \cgalParamNEnd
    \cgalParamNBegin{crown_width_tolerance}
      \cgalParamDescription{mm: the spread of a crown's width read along the arch, added (in
        quadrature) to the population's spread of the typical widths}
      \cgalParamType{`double`}
      \cgalParamDefault{0.7}
    \cgalParamNEnd
    \cgalParamNBegin{feature_depth}
      \cgalParamDescription{mm below the occlusal plane under which a stretch of the arch holds no crown}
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
  const internal::Detection_options o = internal::detection_options(np);
  return internal::fit_dental_arch(internal::prepare_surface(m.arrays, o), frame, internal::to_indices(mesh, m, features),
                                   o);
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_DENTAL_ARCH_H
