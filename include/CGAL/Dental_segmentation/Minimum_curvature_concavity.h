// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_MINIMUM_CURVATURE_CONCAVITY_H
#define CGAL_DENTAL_SEGMENTATION_MINIMUM_CURVATURE_CONCAVITY_H

/// \file Minimum_curvature_concavity.h
/// A concavity test from the minimum principal curvature (jet fitting).

#include <CGAL/Dental_segmentation/Error.h>

#include <CGAL/Dental_segmentation/internal/curvature.h>
#include <CGAL/Dental_segmentation/internal/edge_geometry.h>
#include <CGAL/boost/graph/iterator.h>

#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief Concave where the minimum principal curvature is below `-threshold`.

  The curvature of each vertex comes from `CGAL::Monge_via_jet_fitting` (a degree-2 jet fitted to
  the vertex's `rings`-ring), with the sign that makes a convex bump positive and a valley negative
  for outward normals (area-weighted vertex normals). An edge is
  concave when one of its vertices is. This is the curvature Liao et al. use for the gingiva cut;
  it costs a jet fit per vertex (about 0.7 s for a 100k-face scan with 2 rings), much more than
  `Normal_difference_concavity`.

  \cgalModels `EdgeConcavityTest`
*/
class Minimum_curvature_concavity
{
public:
  /// `threshold` in 1/mm (default 0.6: a valley with a radius under about 1.7 mm), `rings` 1 to 4.
  /// The neighbourhood is counted in rings, so the curvature of a crease depends on the mesh's
  /// resolution: on coarse meshes the fit smooths it (see the user manual).
  explicit Minimum_curvature_concavity(double threshold = 0.6, int rings = 2)
    : m_threshold(threshold), m_rings(rings)
  {
    if(!(threshold >= 0.) || rings < 1 || rings > 4)
      throw Parameter_error("Minimum_curvature_concavity: need threshold >= 0 and 1 <= rings <= 4");
  }
  /// the threshold, 1/mm.
  double threshold() const { return m_threshold; }

  /// the minimum principal curvature of each vertex, in the order of `vertices(mesh)` (0 where
  /// the neighbourhood has fewer than 6 points).
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<double> minimum_curvatures(const TriangleMesh& mesh, const VertexPointMap& vpm) const
  {
    const auto normals = internal::area_weighted_vertex_normals(mesh, vpm);
    auto mark = get(CGAL::dynamic_vertex_property_t<int>(), mesh);
    for(auto v : vertices(mesh))
      put(mark, v, -1);
    std::vector<double> out;
    out.reserve(num_vertices(mesh));
    int stamp = 0;
    for(auto v : vertices(mesh))
      out.push_back(internal::minimum_curvature_at(v, mesh, vpm, m_rings, get(normals, v), mark, ++stamp));
    return out;
  }

  /// for each edge of `mesh`, in the order of `edges(mesh)`, whether it is concave.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<bool> concave_edges(const TriangleMesh& mesh, const VertexPointMap& vpm) const
  {
    const std::vector<double> k = minimum_curvatures(mesh, vpm);
    auto concave = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
    std::size_t i = 0;
    for(auto v : vertices(mesh))
      put(concave, v, k[i++] < -m_threshold);
    return internal::edges_with_a_flagged_vertex(mesh, concave);
  }

private:
  double m_threshold;
  int m_rings;
};

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_MINIMUM_CURVATURE_CONCAVITY_H
