// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_H

// Step 5 on the kept mesh of the gingiva cut: the isoloop families of the teeth, the chosen loop
// per tooth and the face labels. Not templated (the kept mesh is always a `Gingiva_cut::Mesh`),
// so that a build can compile it once.

#include <CGAL/Dental_segmentation/internal/config.h>
#include <CGAL/Dental_segmentation/internal/gingiva_cut_core.h>

#include <limits>
#include <string>
#include <utility>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief One level of a tooth's family of isoloops.

  For a tooth constrained to 1 the *region* at level c is the union of the connected parts of
  {field > c} that hold the tooth's seeds; for a tooth constrained to 0 it is the same with
  1 - field. `level` is always c in (0.5, 1).
*/
struct Isoloop_level
{
  double level = 0;          ///< c, in (0.5, 1)
  /// `true` when the region holds seeds of no other tooth (it is a candidate boundary)
  bool valid = false;
  std::size_t parts = 0;     ///< connected parts of the region
  double length = 0;         ///< length of the region's boundary loops, mm
  double mean_gradient = 0;  ///< length-weighted mean of |grad field| along the loops, 1/mm
  double area = 0;           ///< area of the region (a third of each face per vertex), mm²
};

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief The boundary chosen for one tooth, and the family it was chosen from.
*/
struct Tooth_boundary
{
  std::vector<Isoloop_level> levels; ///< by increasing level
  int chosen = -1;                   ///< index of the chosen level in `levels`, -1 when none
  double level = 0;                  ///< the chosen level (0 when none)
  /// `"isoloop"`, or `"seeds"` when no level is valid (the tooth is its seed patch alone)
  std::string method;
  /// in [0, 1]: how little the region's area changes over the valid levels within 0.1 of the
  /// chosen one (1: not at all; 0: by half or more, or no valid level)
  double stability = 0;
  /// the chosen level's isolines around the tooth (closed polylines, first point not repeated), on
  /// the kept mesh
  std::vector<std::vector<Epick::Point_3> > level_loops;
  /// the boundary of the tooth's faces: after the refinement, closed polylines along mesh edges of
  /// the kept mesh (first point not repeated); without it, `level_loops`
  std::vector<std::vector<Epick::Point_3> > loops;
  double area = 0;                   ///< area of the tooth's faces on the kept mesh, mm²
};

namespace internal {

struct Boundary_options
{
  int isoline_count = 50;        // levels sampled in (0.5, 1)
  double boundary_level = 0.62;  // the valid level nearest to it is chosen
  double minimum_level = 0.52;   // levels below are not used (they run along the 0.5 set)
  // the boundary refinement (band 0: off): each tooth's boundary may move by up to `refinement_band`
  // mm onto a cheaper closed cut, found with one binary graph cut per tooth
  double refinement_band = 4.0;
  double refinement_curvature = 0.8; // 1/mm: an edge's cut cost is its length times exp(-k / this)
  double refinement_field = 0.2;     // weight of the field's term (per mm² and 0.1 of field)
  // faces whose field is this much above the chosen level stay in the tooth (measured on the 62
  // real scans: 0.3 changes nothing but time, -25 %; 0.2 costs 0.01 mm, 0.1 0.06 mm)
  double refinement_core = 0.3;
  // the per-tooth work (isoloop families, level loops, final loops) in parallel with TBB; the
  // results do not depend on it
  bool parallel = false;

  // the options that change results
  bool operator==(const Boundary_options& o) const
  {
    return isoline_count == o.isoline_count && boundary_level == o.boundary_level &&
           minimum_level == o.minimum_level && refinement_band == o.refinement_band &&
           refinement_curvature == o.refinement_curvature && refinement_field == o.refinement_field &&
           refinement_core == o.refinement_core;
  }
};

// What extract_tooth_boundaries() keeps from one call to the next on the same mesh, so that after
// a correction it redoes only what the change of the field reaches: the mesh's areas, centroids
// and edge cut costs, and per tooth what its isoloop family and its refinement read.
//
// A tooth's family is a function of which side of each level (and of 0.5 + the first level) the
// field is at the vertices its flood explored, and of whose seeds those are: when none of them
// changed, the family, its choice and its region are the same, exactly (the loops' lengths and
// gradients stay those of the field they were measured on). A tooth's refinement reads the labels
// of its faces, of its band and of the faces around the band, the seeds there, its level and the
// field at their vertices: when the labels, seeds and level are the same and the field moved by
// less than `refinement_tolerance` at every one of those vertices, its cut is the same (up to a
// tie between two cuts within that tolerance) and it is replayed. The band is then the same,
// exactly: the field must also have moved by less than the margin of every face the band's flood
// tested against its threshold. The tolerance is 1e-4 of the field's range (an isoline moves by
// it over |grad field|), and it changes the refinement's costs by at most 1e-4 / 0.1 of the
// field term's weight per face area. A correction's change of the field falls off by about 5
// times per tooth along the arch (measured on the 100k-face scan). On 1229 corrections of the 62
// real scans (test RealScans.CorrectionsGiveTheLabelsOfAFreshExtraction with
// DENTAL_SEGMENTATION_CORRECTIONS_ON_ALL_SCANS): 1e-5 refined 48 % of the teeth again, 1e-4 41 %,
// both with the labels of a fresh extraction every time; 1e-3 gave other labels once (a tie).
struct Boundary_cache
{
  double refinement_tolerance = 1e-4;
  // of the mesh
  const void* mesh = nullptr;
  std::size_t vertices = 0, faces = 0;
  std::vector<double> vertex_area, face_area;
  std::vector<Epick::Point_3> centroid;
  // per face, 3 each in the order of its halfedges (from mesh.halfedge(f)): the halfedge's target
  // vertex, the face across it (the number of faces: none), its edge, and the distance between
  // the two faces' centroids
  std::vector<std::uint32_t> corner_vertex, across_face, across_edge;
  std::vector<double> across_distance;
  // per vertex, in the order of vertices_around_target() / faces_around_target() from
  // mesh.halfedge(v): its neighbours and its faces (without the border's null face), in
  // compressed rows
  std::vector<std::uint32_t> neighbor_start, neighbor, incident_start, incident;
  std::vector<double> cut_cost;
  double cut_cost_curvature = 0;
  Boundary_options options;
  // per tooth of the last call
  struct Family
  {
    std::vector<std::size_t> seeds;
    int side = 1;
    std::vector<std::size_t> zone;  // the vertices the flood explored or stopped at
    std::vector<int> zone_bucket;   // how many levels the field was above there
    std::vector<char> zone_seed;    // 0 none, 1 the tooth's own seed only, 2 another tooth's
    Tooth_boundary boundary;        // levels, chosen, level, method, stability
    std::vector<std::size_t> region; // the region at the chosen level (the seeds for "seeds")
  };
  struct Refinement
  {
    std::vector<std::size_t> seeds;
    int side = 1;
    double level = 0;
    std::size_t own_faces = 0;                            // faces of the tooth when it started
    // (32-bit indices, as the mesh arrays above: a 1.6M-face scan's records took 160 MB with 64)
    std::vector<std::pair<std::uint32_t, int> > labels;     // face, its label then (0 gingiva, t + 1 tooth t)
    std::vector<std::pair<std::uint32_t, double> > field;   // vertex, field then
    std::vector<std::pair<std::uint32_t, char> > seed_code; // band face, 1 own seed, 2 another's, 3 both
    std::vector<std::pair<std::uint32_t, int> > writes;     // face, its label after
    // the smallest |value - threshold| of the faces the band's flood tested against its threshold
    double band_margin = std::numeric_limits<double>::infinity();
  };
  std::vector<Family> families;
  std::vector<Refinement> refinements;
  bool refined = false; // the refinements are of the last call

  // forgets the teeth of the last call (the next one computes every tooth), not the mesh's data
  void forget_teeth()
  {
    families.clear();
    refinements.clear();
    refined = false;
  }
  // of the last call: how many teeth's families and refinements were computed (not replayed)
  std::size_t computed_families = 0, computed_refinements = 0;
};

// what `extract_tooth_boundaries()` needs of `mesh` alone, whatever the field: its areas,
// centroids, connectivity and (with a refinement) edge costs, into `cache`, unless it holds them
// already for this mesh and these options. It may run while the field is factored.
CGAL_DENTAL_SEGMENTATION_DECL void prepare_boundary_cache(const Gingiva_cut::Mesh& mesh, const Boundary_options& options,
                                                         Boundary_cache& cache);

// The phases of extract_tooth_boundaries()'s refinement, each a list of teeth in increasing order:
// the refined teeth (those with a chosen level), each in the first phase that holds none of the
// earlier teeth near it, where two teeth are near when the boxes of their faces' centroids, one
// grown by `refinement_band`, meet (a tooth's band may then reach the other's faces). Along an
// arch, every other tooth: two phases, or three where the boxes of a curved stretch overlap. The
// teeth of a phase are refined at the same time, each from the labels at the start of the phase.
// `members[t + 1]` lists tooth t's faces.
CGAL_DENTAL_SEGMENTATION_DECL std::vector<std::vector<std::size_t> >
refinement_phases(const std::vector<Tooth_boundary>& boundaries, const std::vector<std::vector<std::size_t> >& members,
                  const std::vector<Epick::Point_3>& centroid, const Boundary_options& options);

// `field` and `seeds` are by vertex index of `mesh`, `values` the teeth's constraint values (0 or
// 1). Fills one `Tooth_boundary` per tooth and returns the kept faces' labels (0 = gingiva, t + 1
// = tooth t): a face belongs to a tooth when two or three of its vertices are in the tooth's
// region at its chosen level, and then, when `refinement_band` > 0, each tooth's boundary moves
// onto the minimum cut of the refinement. With a `cache` (kept by the caller between calls on the
// same mesh), only what changed is computed again.
CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
extract_tooth_boundaries(const Gingiva_cut::Mesh& mesh, const std::vector<double>& field,
                         const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                         const Boundary_options& options, std::vector<Tooth_boundary>& boundaries,
                         Boundary_cache* cache = nullptr);

// The kept mesh cut exactly along each tooth's chosen isoline: a copy of `mesh` whose edges
// crossed by tooth t's level (on its side of the field) are split where the linearly interpolated
// field reaches it, whose faces are split along the level and triangulated, and whose faces are
// labelled t + 1 when they lie in t's region at its level (above it, connected to its seeds),
// else 0. `levels[t]` <= 0 leaves tooth t out (label 0). The copy keeps the vertex indices of
// `mesh` (new vertices come after). Returns the labels by face of `out`.
CGAL_DENTAL_SEGMENTATION_DECL std::vector<int>
cut_along_isoloops(const Gingiva_cut::Mesh& mesh, const std::vector<double>& field,
                   const std::vector<std::vector<std::size_t> >& seeds, const std::vector<double>& values,
                   const std::vector<double>& levels, Gingiva_cut::Mesh& out);

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#  include <CGAL/Dental_segmentation/internal/tooth_boundaries_core_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_BOUNDARIES_CORE_H
