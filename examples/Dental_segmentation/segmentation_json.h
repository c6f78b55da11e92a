// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_EXAMPLES_SEGMENTATION_JSON_H
#define CGAL_DENTAL_SEGMENTATION_EXAMPLES_SEGMENTATION_JSON_H

// What `segment_teeth SCAN --json OUT.json` writes of a segmentation: the Teeth3DS per-vertex FDI
// labels and instances, the jaw, and what the check against the arch model changed. Shared with
// benchmark_segment_teeth, so that the benchmark times the bytes the command writes.

#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>

#include <array>
#include <cstddef>
#include <vector>

namespace Dental_segmentation_examples {

// the FDI number of each tooth label (index 0, the gingiva, unused)
template <typename Segmentation>
std::vector<int> fdi_of_labels(const Segmentation& s)
{
  std::vector<int> fdi(s.teeth().size() + 1, 0);
  for(const auto& tooth : s.teeth())
    fdi[std::size_t(tooth.label)] = tooth.fdi;
  return fdi;
}

// the --json file's content for the scan's `labels` (per face of the file, with its points and
// triangles)
template <typename Segmentation>
CGAL::Dental_segmentation::IO::Teeth3DS_labels
segmentation_json(const Segmentation& s, std::size_t number_of_points,
                  const std::vector<std::array<std::size_t, 3> >& triangles, const std::vector<int>& labels)
{
  namespace DS = CGAL::Dental_segmentation;
  DS::IO::Teeth3DS_labels j = DS::IO::teeth3ds_labels_from_face_labels(
      number_of_points, triangles, labels, fdi_of_labels(s), "", DS::to_string(s.detection().arch.jaw));
  const DS::Tooth_review& review = s.review();
  j.extra["review"] = {{"split", review.splits}, {"merged", review.merges}, {"to_gingiva", review.to_gingiva},
                       {"new_teeth", review.new_teeth}, {"changes", review.changes}};
  return j;
}

} // namespace Dental_segmentation_examples

#endif // CGAL_DENTAL_SEGMENTATION_EXAMPLES_SEGMENTATION_JSON_H
