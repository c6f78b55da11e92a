// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_H

// The non-template core of steps 1 and 2 (occlusal frame, feature points, arch, spokes, seeds).
// It works on plain arrays; the public headers convert any FaceListGraph to them and map the
// results back to the mesh's descriptors. Compiled once in separate-compilation builds.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/internal/arch_model.h>
#include <CGAL/Dental_segmentation/internal/config.h>
#include <CGAL/Dental_segmentation/tooth_numbering.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief The occlusal frame of a scan: the direction from the gum towards the biting surfaces and
  the occlusal plane fitted to the cusp tips.

  `(first_axis, second_axis, up)` is a right-handed orthonormal basis; the first two span the
  occlusal plane, the first along the largest extent of the cusp tips.
*/
struct Occlusal_frame
{
  Epick::Point_3 origin = Epick::Point_3(0, 0, 0); ///< a point of the occlusal plane (the centroid of the cusp tips)
  Epick::Vector_3 up = Epick::Vector_3(0, 0, 1);   ///< unit normal of the occlusal plane, from the gum towards the biting surfaces
  Epick::Vector_3 first_axis = Epick::Vector_3(1, 0, 0);  ///< unit, in the plane
  Epick::Vector_3 second_axis = Epick::Vector_3(0, 1, 0); ///< unit, in the plane
  /// how the direction's axis was found: `"vector area"` (an open scan's boundary loop),
  /// `"principal axis"` (the thinnest axis of the surface), or `"hint"` (the `up_direction` parameter)
  std::string up_source;
  /// how the direction's sign was chosen: `"boundary below"`, `"flat base below"`, `"hint"`
  std::string sign_source;
  double sign_confidence = 0;          ///< in [0, 1]: how clearly the sign cue separated the two sides
  bool refined_from_features = false;  ///< whether `up` is the normal of the plane fitted to the cusp tips
  double refinement_angle = 0;         ///< degrees between the first estimate and `up`
  std::size_t number_of_features = 0;  ///< cusp tips the plane was fitted to

  /// the signed height of `p` above the occlusal plane, mm.
  double height(const Epick::Point_3& p) const { return (p - origin) * up; }
};

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief A tooth feature point: a cusp tip or a high point of an incisal edge, at a vertex.
  \tparam VertexDescriptor the mesh's vertex descriptor
*/
template <typename VertexDescriptor>
struct Tooth_feature
{
  VertexDescriptor vertex{};            ///< the vertex
  Epick::Point_3 point;                 ///< its position
  double height = 0;                    ///< mm above the occlusal plane
  /// mm: its height above the mean height of the surface within `feature_radius` of it (a cusp
  /// tip stands out, a bulge of the gum barely)
  double sharpness = 0;
};

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief A gap between two neighbouring teeth found on the arch: where the best inspection spoke
  crosses the lowest ridge.
*/
struct Interstice
{
  double arch_position = 0;             ///< arc length along `Dental_arch::curve`, mm
  Epick::Point_3 point;                 ///< on the arch curve, in the occlusal plane
  Epick::Vector_3 direction;            ///< unit, the spoke's direction in the occlusal plane
  double spoke_angle = 0;               ///< degrees between the spoke and the arch's normal
  double depth = 0;                     ///< the spoke's highest surface point, mm above the occlusal plane
  double prominence = 0;                ///< how much lower it is than the crowns on both sides, mm
};

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief One tooth of the arch model: where it lies along the arch, its FDI number, and how well
  its width and cusps fit that position.
*/
struct Arch_tooth
{
  double begin = 0;             ///< arc length of its first end (an interstice, or where a crown-high stretch begins), mm
  double end = 0;               ///< arc length of its other end, mm
  int fdi = 0;                  ///< its FDI number (11-48)
  int position = 0;             ///< 1 (central incisor) .. 8 (third molar)
  /// its width against the typical width of its position (times the patient's tooth size), in
  /// standard deviations
  double width_deviation = 0;
  std::size_t features = 0;     ///< feature points on it
  double top = 0;               ///< the depth graph's highest point on it, mm above the occlusal plane
  double begin_angle = 0;       ///< the spoke's angle at its first end, degrees
  double end_angle = 0;         ///< the spoke's angle at its other end, degrees
  /// the evidence of its first end, mm: the prominence of a minimum of the depth graph, or the
  /// concavity of a step; 0 at the end of a crown-high stretch
  double begin_prominence = 0;
  double end_prominence = 0;    ///< the same for its other end
  double width() const { return end - begin; } ///< mm along the arch
};

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief The dental arch in the occlusal plane, its inspection spokes and the interstices they
  found, and the arch's orientation (midline, anterior, the patient's left, the jaw).
*/
struct Dental_arch
{
  std::vector<Epick::Point_3> curve;    ///< samples every `spacing` mm, in the occlusal plane, from one end to the other
  double spacing = 0.5;                 ///< mm between samples (and between spokes)
  /// per sample: the highest surface point on the best spoke (Kondo's depth graph), mm above the
  /// occlusal plane; NaN where no surface lies under the spoke
  std::vector<double> depth_profile;
  /// per sample: what the interstices are minima of, mm: `depth_profile` plus `spoke_width_weight`
  /// times the crown's width along the best spoke (within 3 mm of its highest point), which
  /// narrows at every contact; NaN where no surface lies under the spoke
  std::vector<double> contact_profile;
  std::vector<double> spoke_angle;      ///< per sample: the angle of the best spoke, degrees
  std::vector<Interstice> interstices;  ///< in arch order: the ends of the teeth at a minimum or a step of the depth graph
  std::vector<Arch_tooth> teeth;        ///< the arch model's teeth, in arch order
  double tooth_scale = 1;               ///< the patient's tooth size the model chose, times the typical widths
  double anterior_crowding = 1;         ///< the incisors' and canines' widths along the arch over their typical widths times `tooth_scale`: below 1 when they are crowded
  double model_cost = 0;                ///< nats: the negative log-likelihood of the model's labelling of the arch
  double other_jaw_cost = 0;            ///< nats: the same for the best labelling with the other jaw's widths, without crowding (`model_cost` includes the crowding chosen; `jaw_confidence` compares the two jaws' costs without it)
  double midline_position = 0;          ///< arc length of the midline (between the central incisors), mm
  Epick::Point_3 midline_point;         ///< the midline's point on the curve
  Epick::Vector_3 anterior;             ///< unit, in the plane: from the arch's centre towards the incisors
  Epick::Vector_3 patient_left;         ///< unit, in the plane: towards the patient's left
  Jaw jaw = Jaw::LOWER;                 ///< the jaw, detected or given
  /// in [0, 1]; 1 when given as a hint
  double jaw_confidence = 0;
  std::string jaw_source;               ///< `"hint"`, `"widths"`, `"widths and palate"`
  double central_incisor_width = 0;     ///< mm: the median width of the model's central incisors (0 when none)
  double palate_coverage = 0;           ///< share of the plan area inside the arch covered by the surface (-1: too small an area to tell)
  /// mm: how much deeper that surface lies 16 mm or more from the arch than 8-12 mm from it (a
  /// palate's vault deepens towards its middle; a plaster cast's flat base does not)
  double palate_vault = 0;
  bool symmetric = true;                ///< whether both sides of the midline have teeth (a full arch)

  /// the arch's length, mm.
  double length() const { return curve.size() < 2 ? 0. : spacing * double(curve.size() - 1); }
  /// the curve's point at arc length `s` (clamped to the curve).
  Epick::Point_3 point_at(double s) const
  {
    if(curve.empty())
      return Epick::Point_3(0, 0, 0);
    const double u = std::max(0., std::min(s / spacing, double(curve.size() - 1)));
    const std::size_t i = std::min(std::size_t(u), curve.size() - 1);
    if(i + 1 >= curve.size())
      return curve.back();
    return curve[i] + (u - double(i)) * (curve[i + 1] - curve[i]);
  }
};

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief One tooth found along the arch: its constraint patch, numbering and confidence.
  \tparam VertexDescriptor the mesh's vertex descriptor
*/
template <typename VertexDescriptor>
struct Tooth_seed
{
  /// the constraint patch: the top of the crown, a set of vertices connected over the crown
  std::vector<VertexDescriptor> vertices;
  std::vector<Tooth_feature<VertexDescriptor> > features; ///< the feature points on this tooth that made its seed caps (of an incisor or a canine, those within `seed_depth` of its highest)
  std::size_t order = 0;                ///< 0, 1, ... along the arch
  double arch_begin = 0;                ///< arc length of the interstice (or end) before it, mm
  double arch_end = 0;                  ///< arc length of the interstice (or end) after it, mm
  double arch_position = 0;             ///< arc length of its centre, mm
  Epick::Point_3 tip;                   ///< its highest point
  Tooth_class tooth_class = Tooth_class::MOLAR; ///< from its numbering
  int fdi = 0;                          ///< its FDI number (11-48)
  double value = 1;                     ///< the field's constraint value: 1 for the 1st, 3rd, ... tooth, 0 for the others
  /// in [0, 1]: the weaker of the two interstices' prominences, over 1 mm
  double confidence = 0;
  /// in [0, 1]: how well its width and place fit the numbered position (times the jaw's confidence)
  double numbering_confidence = 0;
};

namespace internal {

// thresholds of steps 1 and 2, all in mm or degrees
struct Detection_options
{
  bool has_up_hint = false;
  std::array<double, 3> up_hint{{0, 0, 1}};
  bool has_jaw_hint = false;
  Jaw jaw_hint = Jaw::LOWER;
  double feature_radius = 2.0;        // a feature is the highest vertex within this distance
  double feature_depth = 4.0;         // features lie at most this far below the occlusal plane
  double feature_sharpness = 0.15;    // and stand at least this much above their surroundings
  double feature_rim_margin = 3.0;    // and lie at least this far (graph distance) from the scan's rim
  bool seed_erosion = true;           // drop the rim of each patch (one ring)
  double seed_radius = 2.5;           // each feature point's cap reaches this far (geodesic)
  double seed_depth = 1.5;            // a seed patch is the crown top down to this depth below the tooth's tip
  double seed_saddle_depth = 0.3;     // and leaves out bumps without a feature point parted from the rest by a deeper saddle
  double arch_smoothing = 6.0;        // the arch curve's kernel width along the arch
  double spoke_half_length = 7.0;     // spokes reach this far on both sides of the arch
  double spoke_spacing = 0.5;         // spokes every this much along the arch
  int spoke_rotations = 7;            // spokes tried at each position
  double spoke_angle_step = 10.0;     // degrees between them
  double spoke_width_weight = 0.25;   // weight of the crown's width along a spoke against its height
  Arch_model_options arch_model;      // the terms of step 2's model of the arch
  bool verbose = false;
};

struct Surface_arrays
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
};

// derived data shared by all stages
struct Prepared_surface
{
  std::vector<std::array<double, 3> > p;
  std::vector<std::array<std::size_t, 3> > tri;
  std::vector<std::vector<std::size_t> > neighbours;
  std::vector<double> border_distance;  // graph distance to the scan's rim (its border loops of 30 mm or more), mm: exact up to
                                        // border_distance_cap, beyond it larger or +inf (+inf too when closed)
  double border_distance_cap = 0;
  std::vector<char> on_border;
  std::vector<double> face_area;
  std::vector<std::array<double, 3> > face_normal; // unit, by the triangles' orientation
  double total_area = 0;
  double border_length = 0;
  bool parallel = false; // the later stages' per-vertex loops with TBB too (as prepared)
};

// (`parallel`: the per-face and per-point work with TBB, when linked; the same result)
// (by value: a caller that needs its arrays no more moves them in, instead of holding a copy)
// (`border_distance_cap`: how far from the rim the distance is needed, rim_distance_needed(): the
// search stops there, 3 mm by default instead of a whole band of the scan)
CGAL_DENTAL_SEGMENTATION_DECL Prepared_surface prepare_surface(Surface_arrays s, bool parallel,
                                                               double border_distance_cap);

// the frame's feature points lie at least this far from the rim (mm)
constexpr double frame_rim_margin = 1.0;

// how far from the rim the stages read the distance to it: the largest of their margins
inline double rim_distance_needed(const Detection_options& o)
{
  return o.feature_rim_margin > frame_rim_margin ? o.feature_rim_margin : frame_rim_margin;
}

// the surface prepared for the stages run with the options `o`
inline Prepared_surface prepare_surface(Surface_arrays s, const Detection_options& o, bool parallel = false)
{
  return prepare_surface(std::move(s), parallel, rim_distance_needed(o));
}

CGAL_DENTAL_SEGMENTATION_DECL Occlusal_frame compute_occlusal_frame(const Prepared_surface& s,
                                                                    const Detection_options& o);

CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_feature<std::size_t> >
detect_tooth_features(const Prepared_surface& s, const Occlusal_frame& frame, const Detection_options& o);

CGAL_DENTAL_SEGMENTATION_DECL Dental_arch
fit_dental_arch(const Prepared_surface& s, const Occlusal_frame& frame,
                const std::vector<Tooth_feature<std::size_t> >& features, const Detection_options& o);

CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_seed<std::size_t> >
compute_tooth_seeds(const Prepared_surface& s, const Occlusal_frame& frame,
                    const std::vector<Tooth_feature<std::size_t> >& features, const Dental_arch& arch,
                    const Detection_options& o);

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#include <CGAL/Dental_segmentation/internal/tooth_detection_core_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_H
