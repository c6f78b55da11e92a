// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_COTANGENT_WEIGHTS_H
#define CGAL_DENTAL_SEGMENTATION_COTANGENT_WEIGHTS_H

/// \file Cotangent_weights.h
/// The cotangent weights (cot alpha + cot beta) / 2, kept positive.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/internal/edge_geometry.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief The cotangent weights w_ij = (cot alpha_ij + cot beta_ij) / 2, clamped to a positive range.

  alpha_ij and beta_ij are the angles opposite to the edge in its two faces (one term on a border
  edge). On real scans about one edge in ten has a negative raw weight (obtuse triangles); such
  weights break the maximum principle (fields far outside [0,1]) and make Cholesky factorisations
  fail. This model therefore clamps each weight to `[min_weight, max_weight]`: negative and tiny
  weights become `min_weight`, and the near-infinite weights of needle or zero-area faces become
  `max_weight`, so that the Laplacian plus any positive constraint term is symmetric positive
  definite.

  \cgalModels `HarmonicFieldWeights`
*/
class Cotangent_weights
{
public:
  /// weights clamped to `[min_weight, max_weight]` (defaults 1e-3 and 1e3).
  /// \throws Parameter_error unless `0 < min_weight <= max_weight`.
  explicit Cotangent_weights(double min_weight = 1e-3, double max_weight = 1e3)
    : m_min(min_weight), m_max(max_weight)
  {
    if(!(min_weight > 0.) || !(max_weight >= min_weight))
      throw Parameter_error("Cotangent_weights: need 0 < min_weight <= max_weight");
  }

  /// the smallest weight.
  double min_weight() const { return m_min; }
  /// the largest weight.
  double max_weight() const { return m_max; }

  /// the weight of each edge of `mesh`, in the order of `edges(mesh)`.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<double> edge_weights(const TriangleMesh& mesh, const VertexPointMap& vpm) const
  {
    std::vector<double> w;
    for(auto e : edges(mesh))
    {
      const auto h = halfedge(e, mesh);
      const double c = 0.5 * (internal::opposite_cotangent(h, mesh, vpm) +
                              internal::opposite_cotangent(opposite(h, mesh), mesh, vpm));
      w.push_back(std::min(m_max, std::max(m_min, c))); // NaN-free: inf -> max, -inf -> min
    }
    return w;
  }

private:
  double m_min, m_max;
};

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_COTANGENT_WEIGHTS_H
