// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_H

// One closed mesh per tooth from a labelled triangle soup (PMP repair, largest component, holes
// filled with PMP::triangulate_refine_and_fair_hole). Not templated, so that a build can compile
// the hole filling and fairing once.

#include <CGAL/Dental_segmentation/internal/config.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief One tooth as a mesh of its own: its faces cut out of the scan, and its open side (the
  tooth's boundary, and any scan hole) closed.
*/
struct Tooth_mesh
{
  typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh; ///< the mesh type of a tooth
  int label = 0;                  ///< the tooth's label in the segmentation
  Mesh mesh;                      ///< the tooth; closed when `closed` is `true`
  std::size_t scan_faces = 0;     ///< faces taken from the scan (its largest connected part)
  std::size_t dropped_faces = 0;  ///< faces of the tooth's label in smaller parts, left out
  std::size_t holes = 0;          ///< border cycles found, and filled, on the cut-out part
  std::size_t faired_holes = 0;   ///< of them, holes whose patch was also faired (smooth)
  bool closed = false;            ///< `true` when no border is left
  double volume = 0;              ///< mm³, when closed (0 otherwise)
};

namespace IO {

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief writes each tooth of `teeth` (from `extract_tooth_meshes()`) into `folder` as a binary PLY,
  named `tooth_<FDI>.ply` by its FDI number (`fdi_of_label[label]`, 0 or beyond the vector: none)
  or else `tooth_label<label>.ply`.

  The folder is created when missing. Each file is written whole, under a temporary name first
  and then renamed, so that an interrupted call leaves no half-written file.
  \param folder the folder
  \param teeth the tooth meshes
  \param fdi_of_label the FDI number of each label (index 0 unused)
  \param comment a comment line written into each file, before the tooth's label and FDI number
  \returns the files' paths, in the order of `teeth`
  \throws Error when the folder cannot be created or a file cannot be written
*/
CGAL_DENTAL_SEGMENTATION_DECL std::vector<std::string>
write_tooth_meshes(const std::string& folder, const std::vector<Tooth_mesh>& teeth, const std::vector<int>& fdi_of_label,
                   const std::string& comment);

} // namespace IO

namespace internal {

// `labels` has one label per triangle of `soup`; one Tooth_mesh per label in [1, max label] that
// has faces, in increasing order of label.
CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_mesh>
tooth_meshes_core(const IO::Triangle_soup& soup, const std::vector<int>& labels, bool fair);

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#if CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION
#  include <CGAL/Dental_segmentation/internal/tooth_meshes_core_impl.h>
#endif

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_H
