// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_CURVATURE_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_CURVATURE_H

// The minimum principal curvature at a vertex from CGAL::Monge_via_jet_fitting, for all vertices
// (Minimum_curvature_concavity) or only the ones a caller needs (the gingiva cut's loops).

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>

#include <Eigen/QR>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// A model of CGAL's `SvdTraits` for the jet fitting's least-squares system (a few dozen points, 6
// unknowns): Eigen's column-pivoting Householder QR instead of `CGAL::Eigen_svd`'s Jacobi SVD,
// the same solution of a full-rank system (to rounding) in a fraction of the time (the SVD was
// most of the gingiva cut's curvature, the critical path of the method). A rank-deficient system
// (the points on a line) gets a basic solution instead of the minimum-norm one. The condition
// number returned is estimated from R's diagonal (the jet fitting only stores it).
struct Jet_fitting_least_squares
{
  typedef double FT;
  typedef CGAL::Eigen_vector<FT> Vector;
  typedef CGAL::Eigen_matrix<FT> Matrix;

  static FT solve(const Matrix& M, Vector& B)
  {
    const Eigen::ColPivHouseholderQR<Matrix::EigenType> qr(M.eigen_object());
    B.eigen_object() = qr.solve(Vector::EigenType(B.eigen_object()));
    const auto d = qr.matrixR().diagonal().cwiseAbs();
    const FT smallest = d.size() > 0 ? d.minCoeff() : FT(0);
    return smallest > 0 ? d.maxCoeff() / smallest : std::numeric_limits<FT>::infinity();
  }
};

// Fits a degree-2 jet to the `rings`-ring of vertices around a vertex and returns its minimum
// principal curvature with the sign that makes a convex bump positive and a valley negative for
// the given outward normal. `Mark` is a read-write vertex property map to int, all different from
// the stamps passed (one new stamp per call). 0 when the neighbourhood has fewer than 6 points.
template <typename TriangleMesh, typename VertexPointMap, typename Mark, typename Vector>
double minimum_curvature_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                            const TriangleMesh& mesh, const VertexPointMap& vpm, int rings,
                            const Vector& outward_normal, Mark& mark, int stamp)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  std::vector<Point> points(1, get(vpm, v));
  std::vector<vertex_descriptor> ring(1, v), next_ring;
  put(mark, v, stamp);
  for(int r = 0; r < rings; ++r)
  {
    next_ring.clear();
    for(vertex_descriptor u : ring)
      if(halfedge(u, mesh) != boost::graph_traits<TriangleMesh>::null_halfedge())
        for(auto h : CGAL::halfedges_around_target(halfedge(u, mesh), mesh))
        {
          const vertex_descriptor w = source(h, mesh);
          if(get(mark, w) != stamp)
          {
            put(mark, w, stamp);
            next_ring.push_back(w);
            points.push_back(get(vpm, w));
          }
        }
    ring.swap(next_ring);
  }
  if(points.size() < 6)
    return 0.;
  CGAL::Monge_via_jet_fitting<Kernel, CGAL::Simple_cartesian<double>, Jet_fitting_least_squares> fitter;
  auto monge = fitter(points.begin(), points.end(), 2, 2);
  if(outward_normal.squared_length() > 0)
    monge.comply_wrt_given_normal(outward_normal);
  // CGAL's curvatures are negative on a convex bump for an outward normal: flip the sign, which
  // makes its maximum curvature our minimum
  return -CGAL::to_double(monge.principal_curvatures(0));
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_CURVATURE_H
