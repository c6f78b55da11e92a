// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_H

// The gingiva cut on a CGAL::Surface_mesh (plane sweep, curvature energy, split along the plane), compiled once
// into the package's library: jet fitting is among the slowest headers to compile.
// The public front (gingiva_cut.h) copies any FaceListGraph into this mesh type.

#include <CGAL/Dental_segmentation/internal/config.h>
#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationGingiva
  \brief One plane of the gingiva cut's sweep, at `height` mm above the occlusal plane (negative:
  below it).
*/
struct Sweep_plane
{
  double height = 0;              ///< signed height above the occlusal plane, mm
  std::size_t closed_loops = 0;   ///< closed curves of the section, at least `minimum_loop_length` long
  std::size_t open_curves = 0;    ///< curves from the scan's rim to its rim, at least `minimum_loop_length` long
  /// whether the plane counts as cutting "one loop": one closed loop and no open curve, or, on an
  /// open scan, only open curves (the one loop that the scan's rim interrupts)
  bool admissible = false;
  /// the sample variance of the minimum principal curvature at the section's points (admissible planes only)
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// `energy` mapped linearly to [0, 1] over the admissible planes
  double normalised_energy = std::numeric_limits<double>::quiet_NaN();
};

/*!
  \ingroup PkgDentalSegmentationGingiva
  \brief The result of `cut_gingiva()`: the kept (teeth) part of the scan as a new mesh, a map from
  its faces to the input's faces, and the vertices that take the value 0.5 in the harmonic field.
*/
struct Gingiva_cut
{
  /// the type of the kept part
  typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
  /// the kept part: the input above the cut plane, with the small pieces the cut leaves removed
  Mesh mesh;
  /// for each face of `mesh` (by index): the index of the input face it lies in (the order of
  /// `faces(input)`); clipping splits input faces, so several faces may share one
  std::vector<std::size_t> input_face;
  std::size_t number_of_input_faces = 0; ///< faces of the input
  /// for each vertex of `mesh` (by index): the index of the input vertex at its place (the order
  /// of `vertices(input)`), or `no_input_vertex` for the vertices the clip creates on the plane
  std::vector<std::size_t> input_vertex;
  /// the value of `input_vertex` for a vertex the clip created
  static constexpr std::size_t no_input_vertex = std::size_t(-1);
  /// the vertices of `mesh` on the cut plane (the paper's loop, value 0.5)
  std::vector<Mesh::Vertex_index> cut_vertices;
  /// the other vertices of `mesh` on the scan's rim (its border loops of 30 mm or more): on an open
  /// intraoral scan, the gingiva's edge above the plane, also given 0.5
  std::vector<Mesh::Vertex_index> rim_vertices;
  bool clipped = false;       ///< whether a plane was chosen and the mesh clipped
  double cut_height = 0;      ///< height of the cut plane above the occlusal plane, mm (negative)
  Epick::Plane_3 plane;       ///< the cut plane, its normal towards the kept side
  /// how the plane was chosen: `"energy"` (the paper's rule: the first plane whose normalised
  /// energy is below the threshold and stops decreasing), `"last plane"` (no such plane: the
  /// lowest admissible one) or `"none"` (no admissible plane: nothing clipped)
  std::string method;
  bool open_scan = false;     ///< whether the admissible planes were those of an open scan
  std::string message;        ///< what happened when a fallback was used, empty otherwise
  std::vector<Sweep_plane> planes; ///< every plane tried, from the occlusal plane down
  std::size_t chosen_plane = 0;    ///< index in `planes` of the chosen one (when `clipped`)
  double time_sweep = 0;      ///< seconds: heights, sections and loop counts
  double time_curvature = 0;  ///< seconds: jet fits at the sections' vertices
  double time_clip = 0;       ///< seconds: the split along the plane, small pieces, face map, constraints

  /// the vertices given 0.5: `cut_vertices` then `rim_vertices`
  std::vector<Mesh::Vertex_index> constraint_vertices() const
  {
    std::vector<Mesh::Vertex_index> all(cut_vertices);
    all.insert(all.end(), rim_vertices.begin(), rim_vertices.end());
    return all;
  }

  /// Labels on the input's faces from labels on the faces of `mesh` (by index): an input face
  /// takes the label of the kept faces that cover most of its kept area; faces cut away get 0.
  std::vector<int> labels_on_input_faces(const std::vector<int>& labels_on_kept_faces) const;
};

namespace internal {

struct Gingiva_cut_options
{
  double step = 1.;                 // d, mm
  double energy_threshold = 0.5;    // on the normalised energy
  double margin = 1.;               // extra depth below the chosen plane, mm
  double minimum_depth = 13.;       // the cut is at least this far below the occlusal plane, mm
  double sample_spacing = 1.;       // the energy's points along a section, mm apart
  double minimum_loop_length = 10.; // shorter section curves are ignored, mm
  double minimum_rim_length = 30.;  // border loops at least this long are the scan's rim, mm
  int curvature_rings = 2;
  bool verbose = false;
  bool parallel = false; // the sweep's planes and curvatures with TBB (the same result)
};

// `cut.mesh` holds a copy of the input, `cut.input_face` and `cut.input_vertex` the input face
// and vertex of each of its faces and vertices; clips the copy in place and fills the rest of `cut`
CGAL_DENTAL_SEGMENTATION_DECL void cut_gingiva_core(Gingiva_cut& cut, const Occlusal_frame& frame,
                                                    const Gingiva_cut_options& o);

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#include <CGAL/Dental_segmentation/internal/gingiva_cut_core_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_GINGIVA_CUT_CORE_H
