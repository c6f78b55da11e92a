// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_TOOTH_SEEDS_H
#define CGAL_DENTAL_SEGMENTATION_TOOTH_SEEDS_H

/// \file tooth_seeds.h
/// Step 2b: one constraint patch per tooth, with alternating values and FDI numbers; and
/// `detect_teeth()`, which runs steps 1 and 2 in one call.

#include <CGAL/Dental_segmentation/dental_arch.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>
#include <CGAL/Dental_segmentation/tooth_features.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>

#include <CGAL/Real_timer.h>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief makes one constraint patch per tooth of the arch model (`Dental_arch::teeth`).

  Each tooth is the stretch of the arch between its two ends (bounded by their rotated
  spokes, shrunk by 12 % of its width and at least 0.6 mm on both ends, and `spoke_half_length`
  across). Its patch is the top of its crown: the union of its feature points' caps, each the
  vertices connected to the feature point within `seed_radius` (geodesic) and down to
  `seed_depth` below it (a molar's buccal and lingual cusps stand at different heights, and each
  is a top of the crown), within 1.5 mm (along the arch) of the tooth's feature points and, on the
  outer side of the two outermost teeth, not past their outermost feature point (the retromolar
  gum behind a last molar can rise as high as its distal edge); a tooth without feature points
  takes its stretch's part down to `seed_depth` below its highest point, and has no patch when
  that point lies more than `feature_depth` below the occlusal plane (no crown reaches that
  low: the stretch holds gum only, for example beside a displaced tooth that stands outside it).
  Of the patch's connected
  parts it keeps the tip's and every part with a feature point at least a fifth of the largest (in
  the two outermost teeth, only those not wholly past the tip's part along the arch: that is the
  retromolar pad), minus the bumps of its height without a feature point that a saddle more than
  `seed_saddle_depth` below their top parts from the rest (the edge of the next crown reached over
  the contact), minus the patch's rim (one ring); so a molar's cusps form one patch or a few large
  ones, never isolated points. An outermost group is dropped as a fold of gum or cheek past the
  arch's end when it has a single feature point and is narrower than 6 mm or more than 1 mm lower
  than its neighbour, or when its patch's vertex normals are more than 45 degrees from the
  occlusal direction on average.
  Values alternate along the arch: 1 for the first, third, ... tooth (Liao's Omega_1),
  0 for the others (Omega_2).

  FDI numbers are the arch model's (`fit_dental_arch()`), which chose each tooth's position
  together with the interstices; a missing tooth leaves a gap in the numbers. The class follows
  from the position; the numbering confidence is the jaw's confidence times how well the tooth's
  width fits its position (exp(-z^2 / 2)).

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \param mesh the scan, in mm
  \param frame its occlusal frame
  \param features its feature points (each is attached to the tooth it lies on)
  \param arch its arch, from `fit_dental_arch()`
  \param np optional named parameters: `vertex_point_map`, `seed_depth` (mm below each feature
         point, default 1.5), `seed_radius` (mm, geodesic from each feature point, default 2.5), `seed_saddle_depth` (mm, default 0.3; at least 0), `feature_depth` (mm, default 4.0, as in `detect_tooth_features()`), and the spoke parameters of `fit_dental_arch()`, which must be the same as there
  \returns the teeth in arch order
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
std::vector<Tooth_seed<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> > compute_tooth_seeds(
    const TriangleMesh& mesh, const Occlusal_frame& frame,
    const std::vector<Tooth_feature<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> >& features,
    const Dental_arch& arch, const NamedParameters& np = parameters::default_values())
{
  const auto m = internal::mesh_arrays(mesh, np);
  const internal::Detection_options o = internal::detection_options(np);
  const auto seeds = internal::compute_tooth_seeds(internal::prepare_surface(m.arrays, o), frame,
                                                   internal::to_indices(mesh, m, features), arch, o);
  std::vector<Tooth_seed<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> > out;
  for(const auto& s : seeds)
    out.push_back(internal::to_descriptor(s, m.vertex_of));
  return out;
}

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief The result of `detect_teeth()`: everything steps 1 and 2 found, and their times.
*/
template <typename TriangleMesh>
struct Teeth_detection
{
  /// the mesh's vertex descriptor
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Occlusal_frame frame;                                ///< step 1a
  std::vector<Tooth_feature<vertex_descriptor> > features; ///< step 1b
  Dental_arch arch;                                    ///< step 2a
  std::vector<Tooth_seed<vertex_descriptor> > teeth;   ///< step 2b, in arch order
  double time_prepare = 0;  ///< seconds to convert and prepare the mesh
  double time_frame = 0;    ///< seconds of `compute_occlusal_frame()`
  double time_features = 0; ///< seconds of `detect_tooth_features()`
  double time_arch = 0;     ///< seconds of `fit_dental_arch()`
  double time_seeds = 0;    ///< seconds of `compute_tooth_seeds()`
};

namespace internal {

// detect_teeth(), and `alongside(frame)` as soon as the occlusal frame is known: at the same time
// as the rest of the detection (features, arch, seeds) when `parallel`; after it otherwise, and
// then only when a tooth was found. `alongside` must not touch the detection's result. When both
// throw, the detection's error is the one thrown.
template <typename TriangleMesh, typename NamedParameters, typename Alongside>
Teeth_detection<TriangleMesh> detect_teeth_and(const TriangleMesh& mesh, const NamedParameters& np,
                                               bool parallel, const Alongside& alongside)
{
  Teeth_detection<TriangleMesh> r;
  CGAL::Real_timer timer;
  timer.start();
  auto m = internal::mesh_arrays(mesh, np);
  const Detection_options o = internal::detection_options(np);
  // the arrays are moved in (only the vertices' descriptors are needed after)
  const Prepared_surface s = internal::prepare_surface(std::move(m.arrays), o, internal::use_parallelism(np));
  r.time_prepare = timer.time();
  timer.reset();
  r.frame = internal::compute_occlusal_frame(s, o);
  r.time_frame = timer.time();
  const auto rest = [&] {
    CGAL::Real_timer t;
    t.start();
    const auto features = internal::detect_tooth_features(s, r.frame, o);
    r.features = internal::to_descriptors(features, m.vertex_of);
    r.time_features = t.time();
    t.reset();
    r.arch = internal::fit_dental_arch(s, r.frame, features, o);
    r.time_arch = t.time();
    t.reset();
    for(const auto& tooth : internal::compute_tooth_seeds(s, r.frame, features, r.arch, o))
      r.teeth.push_back(internal::to_descriptor(tooth, m.vertex_of));
    r.time_seeds = t.time();
  };
  const Occlusal_frame frame = r.frame;
  if(parallel)
    internal::parallel_invoke(true, rest, [&] { alongside(frame); });
  else
  {
    rest();
    if(!r.teeth.empty())
      alongside(frame);
  }
  return r;
}

} // namespace internal

/*!
  \ingroup PkgDentalSegmentationTeeth
  \brief runs steps 1 and 2 on a scan: `compute_occlusal_frame()`, `detect_tooth_features()`,
  `fit_dental_arch()`, `compute_tooth_seeds()`, preparing the mesh once.

  \param mesh the scan, in mm, in any pose
  \param np the named parameters of the four functions
  \throws Input_error when the mesh is not a usable triangle mesh or shows no dental arch.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Teeth_detection<TriangleMesh> detect_teeth(const TriangleMesh& mesh,
                                           const NamedParameters& np = parameters::default_values())
{
  return internal::detect_teeth_and(mesh, np, false, [](const Occlusal_frame&) {});
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_TOOTH_SEEDS_H
