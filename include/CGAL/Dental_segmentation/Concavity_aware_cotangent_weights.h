// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_CONCAVITY_AWARE_COTANGENT_WEIGHTS_H
#define CGAL_DENTAL_SEGMENTATION_CONCAVITY_AWARE_COTANGENT_WEIGHTS_H

/// \file Concavity_aware_cotangent_weights.h
/// Liao et al. 2015, eq. 6: cotangent weights made small on concave edges.

#include <CGAL/Dental_segmentation/Cotangent_weights.h>
#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/internal/edge_geometry.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief The normal-difference concavity test (Au et al. 2012, as in the design notes, A1).

  A vertex i is concave when some neighbour j has
  `<(p_i - p_j) / |p_i - p_j|, n_j - n_i> > threshold`, with n the unit vertex normals: the
  normals converge across the edge, as in a valley. An edge is concave when one of its vertices is. The vertex normals are the
  normalised sums of the area-weighted normals of the vertex's faces; they must point out of the
  solid (a consistently oriented mesh).

  The test compares normals one edge apart: on a finer mesh of the same surface the normals of
  neighbours differ less, it flags fewer vertices, and the field would see the creases less the
  finer the scan (the 100k-face real scan subdivided into 1.6M faces: TSA 0.927, boundary error
  0.67 mm). Below a `resolution` (in mm; 0.3, about the median edge length of a 100k-face arch,
  the finest the defaults were measured on), the test is therefore made per millimetre: on a mesh
  whose median edge length h is below it, the threshold is `threshold` times h / `resolution`,
  the same difference of normals per mm of a crease. Meshes at `resolution` or coarser are tested
  as before (the 62 real scans' labels are the same).

  \cgalModels `EdgeConcavityTest`
*/
class Normal_difference_concavity
{
public:
  /// `threshold` in [0, 2]: larger flags fewer edges (default 0.1; 0.001 flags about 38 % of the
  /// edges of a real scan); `resolution` in mm, >= 0 (0: the test counts in edges at every
  /// resolution).
  explicit Normal_difference_concavity(double threshold = 0.1, double resolution = 0.3)
    : m_threshold(threshold), m_resolution(resolution)
  {
    if(!(threshold >= 0. && threshold <= 2.))
      throw Parameter_error("Normal_difference_concavity: the threshold must be in [0, 2]");
    if(!(resolution >= 0. && resolution <= 100.))
      throw Parameter_error("Normal_difference_concavity: the resolution must be in [0, 100] mm");
  }
  /// the threshold.
  double threshold() const { return m_threshold; }
  /// the resolution (mm) below which the test is made in millimetres.
  double resolution() const { return m_resolution; }

  /// for each edge of `mesh`, in the order of `edges(mesh)`, whether it is concave.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<bool> concave_edges(const TriangleMesh& mesh, const VertexPointMap& vpm) const
  {
    typedef typename boost::property_traits<VertexPointMap>::value_type Point;
    typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
    typedef typename Kernel::Vector_3 Vector;
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
    // each face normal computed once (PMP::compute_vertex_normals recomputes them around every
    // vertex, three times slower here)
    const auto normals = internal::area_weighted_vertex_normals(mesh, vpm);
    auto concave = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
    for(vertex_descriptor v : vertices(mesh))
      put(concave, v, false);
    // the mesh's resolution: its median edge length
    double h = 0;
    if(m_resolution > 0)
    {
      std::vector<double> lengths;
      for(auto e : edges(mesh))
        lengths.push_back(std::sqrt(CGAL::to_double(
            CGAL::squared_distance(get(vpm, source(halfedge(e, mesh), mesh)), get(vpm, target(halfedge(e, mesh), mesh))))));
      if(!lengths.empty())
      {
        std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
        h = lengths[lengths.size() / 2];
      }
    }
    const bool finer = m_resolution > 0 && h > 0 && h < m_resolution;
    const double threshold = finer ? m_threshold * h / m_resolution : m_threshold;
    for(auto e : edges(mesh))
    {
      const auto hd = halfedge(e, mesh);
      const vertex_descriptor i = source(hd, mesh), j = target(hd, mesh);
      const Vector d = get(vpm, i) - get(vpm, j);
      const double len = std::sqrt(CGAL::to_double(d.squared_length()));
      if(!(len > 0.))
        continue;
      const Vector dn_ij = get(normals, j) - get(normals, i);
      // the test is symmetric in i and j: <(p_j - p_i), n_i - n_j> is the same number
      const double s = CGAL::to_double(d * dn_ij) / len;
      if(s > threshold)
      {
        put(concave, i, true);
        put(concave, j, true);
      }
    }
    return internal::edges_with_a_flagged_vertex(mesh, concave);
  }

private:
  double m_threshold;
  double m_resolution;
};

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief Liao et al. 2015, eq. 6: w*_ij = gamma_ij (cot alpha_ij + cot beta_ij) / 2, with
  gamma_ij = `concavity_factor` on concave edges and 1 elsewhere.

  The cotangent part is `Cotangent_weights` (clamped to a positive range). The concavity test is a
  model of `EdgeConcavityTest`, by default `Normal_difference_concavity`. With the small factor
  (default 0.01, from three independent implementations), the field changes fast across the
  concave crease at a tooth's neck and between teeth, which is where the boundaries are.

  \tparam ConcavityTest a model of `EdgeConcavityTest`

  \cgalModels `HarmonicFieldWeights`
*/
template <typename ConcavityTest = Normal_difference_concavity>
class Concavity_aware_cotangent_weights
{
public:
  /// \throws Parameter_error unless `0 < concavity_factor <= 1`.
  explicit Concavity_aware_cotangent_weights(double concavity_factor = 0.01,
                                             const ConcavityTest& test = ConcavityTest(),
                                             const Cotangent_weights& cotangent = Cotangent_weights())
    : m_factor(concavity_factor), m_test(test), m_cotangent(cotangent)
  {
    if(!(concavity_factor > 0. && concavity_factor <= 1.))
      throw Parameter_error("Concavity_aware_cotangent_weights: the concavity factor must be in (0, 1]");
  }

  /// the factor gamma of concave edges.
  double concavity_factor() const { return m_factor; }
  /// the concavity test.
  const ConcavityTest& concavity_test() const { return m_test; }
  /// whether `edge_weights()` computes the cotangents and the concavity test at the same time, on
  /// two threads (with TBB; without it, one after the other). The weights are the same either way.
  /// Default `false`; `segment_teeth()` sets it unless it runs with `CGAL::Sequential_tag`. The
  /// concavity test must then be safe to call beside the cotangents: it may read `mesh` and add
  /// dynamic property maps to it, as `Normal_difference_concavity` and
  /// `Minimum_curvature_concavity` do, but change nothing else.
  void set_parallel(bool parallel) { m_parallel = parallel; }
  /// see `set_parallel()`
  bool parallel() const { return m_parallel; }

  /// the weight of each edge of `mesh`, in the order of `edges(mesh)`.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<double> edge_weights(const TriangleMesh& mesh, const VertexPointMap& vpm) const
  {
    std::vector<double> w;
    std::vector<bool> concave;
    internal::parallel_invoke(
        m_parallel, [&] { w = m_cotangent.edge_weights(mesh, vpm); },
        [&] { concave = m_test.concave_edges(mesh, vpm); });
    for(std::size_t k = 0; k < w.size(); ++k)
      if(concave[k])
        w[k] *= m_factor;
    return w;
  }

private:
  double m_factor;
  ConcavityTest m_test;
  Cotangent_weights m_cotangent;
  bool m_parallel = false;
};

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief the default concavity-aware weights (normal-difference test) from named parameters.

  \cgalNamedParamsBegin
    \cgalParamNBegin{concavity_factor}
      \cgalParamDescription{gamma on concave edges}
      \cgalParamType{`double`} \cgalParamDefault{0.01}
    \cgalParamNEnd
    \cgalParamNBegin{concavity_threshold}
      \cgalParamDescription{the threshold of `Normal_difference_concavity`}
      \cgalParamType{`double`} \cgalParamDefault{0.1}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <typename NamedParameters = parameters::Default_named_parameters>
Concavity_aware_cotangent_weights<> make_concavity_aware_cotangent_weights(
    const NamedParameters& np = parameters::default_values())
{
  const double factor = parameters::choose_parameter(parameters::get_parameter(np, internal_np::concavity_factor), 0.01);
  const double threshold =
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::concavity_threshold), 0.1);
  return Concavity_aware_cotangent_weights<>(factor, Normal_difference_concavity(threshold));
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_CONCAVITY_AWARE_COTANGENT_WEIGHTS_H
