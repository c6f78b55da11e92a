// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_SYNTHETIC_JAW_H
#define CGAL_DENTAL_SEGMENTATION_SYNTHETIC_JAW_H

/// \file Synthetic_jaw.h
/// A procedural dental arch with known labels, for examples, tests and benchmarks.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/tooth_numbering.h>
#include <CGAL/Dental_segmentation/internal/config.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/// \ingroup PkgDentalSegmentationSyntheticJaw
/// The kind of scan the generator imitates.
enum class Scan_style
{
  INTRAORAL, ///< an open surface with a ragged boundary on the gingiva, no base
  PLASTER    ///< a closed model of a plaster cast with a flat base, as in Liao et al. 2015
};

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief The ground truth of one generated tooth.
*/
struct Synthetic_tooth
{
  int label = 0;                        ///< the face label of the tooth, 1..K along the arch
  int fdi = 0;                          ///< its FDI number (11-48)
  Tooth_class tooth_class = Tooth_class::MOLAR; ///< its class
  /// cusp tips (canines, premolars, molars) or the two incisal edge ends (incisors), on the surface
  std::vector<Epick::Point_3> feature_points;
  Epick::Point_3 crown_tip;             ///< the crown's highest point (along the occlusal direction)
  double mesiodistal_width = 0;         ///< crown width along the arch, mm
  double buccolingual_width = 0;        ///< crown width across the arch, mm
  bool has_bracket = false;             ///< whether an orthodontic bracket is bonded to it (`Synthetic_jaw_options::brackets`)
  Epick::Point_3 bracket;               ///< then the middle of the bracket's outer face, on the surface
};

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief A generated dental arch: a triangle mesh in mm with its ground truth.

  The mesh is a valid 2-manifold (closed for `Scan_style::PLASTER`, one boundary loop for
  `Scan_style::INTRAORAL`) whose faces are numbered `0..n-1`.
*/
struct Synthetic_jaw
{
  typedef Epick Kernel;                          ///< the kernel
  typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh; ///< the mesh type

  Mesh mesh;                        ///< the surface, in mm
  std::vector<int> face_labels;     ///< per face (by index): 0 = gingiva, 1..K = teeth along the arch
  std::vector<Synthetic_tooth> teeth; ///< the teeth, `teeth[k-1]` has label `k`
  Kernel::Vector_3 occlusal_up;     ///< unit vector from the gum towards the biting surfaces
  Jaw jaw = Jaw::LOWER;             ///< the jaw
  Scan_style style = Scan_style::INTRAORAL; ///< the style
  Kernel::Aff_transformation_3 pose; ///< the rigid motion applied after generation
  double target_edge_length = 0;    ///< the edge length the surface was remeshed to, mm
  std::uint64_t seed = 0;           ///< the seed it was made with
};

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief The options of `make_synthetic_jaw()`, as a plain structure.
*/
struct Synthetic_jaw_options
{
  Jaw jaw = Jaw::LOWER;                     ///< upper or lower arch
  Scan_style style = Scan_style::INTRAORAL; ///< intraoral or plaster
  std::size_t number_of_faces = 50000;      ///< target face count (5,000 to 5,000,000), met within about 15 %
  std::vector<int> missing_teeth;           ///< FDI numbers of teeth left out (their place stays a gap)
  bool third_molars = false;                ///< whether the third molars (x8) are there
  double crowding = 0;                      ///< 0 = ideal arch; 1 = strong crowding (rotations about 20 degrees, shifts about 1 mm)
  double noise_amplitude = 0;               ///< scan noise along the normals, mm (uniform in [-a, a])
  /// whether an orthodontic bracket is bonded to the buccal face of every crown: a rounded box
  /// about 3 to 4 mm wide (along the arch), 2.6 mm high and protruding 1.5 mm, at mid-height of the
  /// visible crown; its faces carry the tooth's label. There is no archwire.
  bool brackets = false;
  /// upper jaws: whether the surface covers the palate (the roof of the mouth between the lingual
  /// gums, as most upper intraoral scans and every upper plaster cast do). Without it an intraoral
  /// scan ends at the lingual gum like a lower one (a trimmed scan), and a plaster model is a
  /// horseshoe like a lower one. An upper plaster model with its palate stands on a flat base plate
  /// under the palate, 11 mm below the arch plane (8 mm otherwise). Ignored for lower jaws.
  bool palate = true;
  std::uint64_t seed = 1;                   ///< everything random derives from it
  bool has_pose = false;                    ///< whether `pose` is applied
  Epick::Aff_transformation_3 pose;         ///< a rigid motion applied last
};

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief generates a dental arch from `options`. Deterministic: the same options give the same mesh.

  \throws Parameter_error when an option is out of range.
*/
CGAL_DENTAL_SEGMENTATION_DECL Synthetic_jaw make_synthetic_jaw(const Synthetic_jaw_options& options);

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief a random rigid motion (uniform rotation, translation up to `max_translation` mm in each
  coordinate), deterministic by `seed`.
*/
CGAL_DENTAL_SEGMENTATION_DECL Epick::Aff_transformation_3
random_rigid_transformation(std::uint64_t seed, double max_translation = 50.);

/*!
  \ingroup PkgDentalSegmentationSyntheticJaw
  \brief generates a procedural dental arch with known labels.

  The crowns (incisors with an incisal edge, canines with one cusp, premolars with two, molars with
  four or five, at real sizes) are placed along an arch curve about 50 mm wide and 45 mm deep and
  united with a band of gingiva (and, on an upper jaw, a palate); the union has a concave
  crease at every tooth's neck and narrow interproximal gaps. The surface is sampled in coordinates
  that follow the arch, which makes it free of self-intersections by construction, then remeshed with
  `CGAL::Polygon_mesh_processing::isotropic_remeshing()`; each face is labelled by the part of
  the union (gingiva or a tooth) nearest to it.

  \tparam NamedParameters a sequence of named parameters

  \cgalNamedParamsBegin
    \cgalParamNBegin{jaw}
      \cgalParamDescription{upper or lower jaw}
      \cgalParamType{`Jaw`} \cgalParamDefault{`Jaw::LOWER`}
    \cgalParamNEnd
    \cgalParamNBegin{scan_style}
      \cgalParamDescription{an open intraoral scan, or a closed plaster model with a base}
      \cgalParamType{`Scan_style`} \cgalParamDefault{`Scan_style::INTRAORAL`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_faces}
      \cgalParamDescription{target face count (5000 to 5000000)}
      \cgalParamType{`std::size_t`} \cgalParamDefault{50000}
    \cgalParamNEnd
    \cgalParamNBegin{missing_teeth}
      \cgalParamDescription{FDI numbers of the teeth to leave out}
      \cgalParamType{`std::vector<int>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{third_molars}
      \cgalParamDescription{whether the jaw has its two third molars (16 teeth instead of 14)}
      \cgalParamType{`bool`} \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{palate}
      \cgalParamDescription{upper jaws: whether the surface covers the palate (see `Synthetic_jaw_options::palate`)}
      \cgalParamType{`bool`} \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{crowding}
      \cgalParamDescription{amount of per-tooth rotation and shift (0 to 2)}
      \cgalParamType{`double`} \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{noise_amplitude}
      \cgalParamDescription{scan noise along the normals in mm}
      \cgalParamType{`double`} \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{brackets}
      \cgalParamDescription{whether every crown has an orthodontic bracket on its buccal face (see `Synthetic_jaw_options::brackets`)}
      \cgalParamType{`bool`} \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{random_seed}
      \cgalParamDescription{the seed of the shape variations, crowding and noise: the same seed gives the same mesh}
      \cgalParamType{`std::uint64_t`} \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{rigid_transformation}
      \cgalParamDescription{a rigid motion applied to the result (mesh and ground truth)}
      \cgalParamType{`Epick::Aff_transformation_3`} \cgalParamDefault{the identity}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <typename NamedParameters = parameters::Default_named_parameters>
Synthetic_jaw make_synthetic_jaw(const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  Synthetic_jaw_options o;
  o.jaw = choose_parameter(get_parameter(np, internal_np::jaw), o.jaw);
  o.style = choose_parameter(get_parameter(np, internal_np::scan_style), o.style);
  o.number_of_faces = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::number_of_faces), o.number_of_faces));
  o.missing_teeth = choose_parameter(get_parameter(np, internal_np::missing_teeth), o.missing_teeth);
  o.third_molars = choose_parameter(get_parameter(np, internal_np::third_molars), o.third_molars);
  o.palate = choose_parameter(get_parameter(np, internal_np::palate), o.palate);
  o.crowding = choose_parameter(get_parameter(np, internal_np::crowding), o.crowding);
  o.noise_amplitude = choose_parameter(get_parameter(np, internal_np::noise_amplitude), o.noise_amplitude);
  o.brackets = choose_parameter(get_parameter(np, internal_np::brackets), o.brackets);
  o.seed = static_cast<std::uint64_t>(choose_parameter(get_parameter(np, internal_np::random_seed), o.seed));
  o.has_pose = !is_default_parameter<NamedParameters, internal_np::rigid_transformation_t>::value;
  o.pose = choose_parameter(get_parameter(np, internal_np::rigid_transformation), o.pose);
  return make_synthetic_jaw(o);
}

/// \ingroup PkgDentalSegmentationSyntheticJaw
/// "intraoral" or "plaster".
inline std::string to_string(Scan_style s) { return s == Scan_style::PLASTER ? "plaster" : "intraoral"; }

} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#include <CGAL/Dental_segmentation/internal/Synthetic_jaw_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_SYNTHETIC_JAW_H
