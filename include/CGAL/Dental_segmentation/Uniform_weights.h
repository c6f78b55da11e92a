// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_UNIFORM_WEIGHTS_H
#define CGAL_DENTAL_SEGMENTATION_UNIFORM_WEIGHTS_H

/// \file Uniform_weights.h
/// The graph Laplacian's weights, the simple reference.

#include <CGAL/boost/graph/iterator.h>

#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief Weight 1 on every edge: the graph Laplacian.

  \cgalModels `HarmonicFieldWeights`
*/
struct Uniform_weights
{
  /// the weight of each edge of `mesh`, in the order of `edges(mesh)`: all 1.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<double> edge_weights(const TriangleMesh& mesh, const VertexPointMap&) const
  {
    return std::vector<double>(static_cast<std::size_t>(std::distance(edges(mesh).begin(), edges(mesh).end())), 1.);
  }
};

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_UNIFORM_WEIGHTS_H
