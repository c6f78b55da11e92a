// The benchmarks' floor: one Eigen SimplicialLDLT analyse + factorise + solve of the plain
// cotangent Laplacian plus the identity, on the same mesh.
#ifndef DENTAL_SEGMENTATION_BENCHMARK_FLOOR_H
#define DENTAL_SEGMENTATION_BENCHMARK_FLOOR_H

#include <CGAL/Dental_segmentation/Cotangent_weights.h>

#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

namespace benchmark_floor {

inline double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// the floor: SimplicialLDLT of (plain cotangent Laplacian + I), analyse + factorise + solve
template <typename Mesh>
inline double floor_time(const Mesh& m)
{
  const std::vector<double> w = CGAL::Dental_segmentation::Cotangent_weights().edge_weights(m, m.points());
  std::vector<Eigen::Triplet<double> > t;
  std::vector<double> d(m.number_of_vertices(), 1.);
  std::size_t k = 0;
  for(auto e : edges(m))
  {
    const int i = int(source(halfedge(e, m), m)), j = int(target(halfedge(e, m), m));
    t.emplace_back(i, j, -w[k]);
    t.emplace_back(j, i, -w[k]);
    d[std::size_t(i)] += w[k];
    d[std::size_t(j)] += w[k];
    ++k;
  }
  for(std::size_t i = 0; i < d.size(); ++i)
    t.emplace_back(int(i), int(i), d[i]);
  Eigen::SparseMatrix<double> A(int(d.size()), int(d.size()));
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const double t0 = now();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver;
  solver.compute(A);
  Eigen::VectorXd x = solver.solve(b);
  const double t1 = now();
  if(solver.info() != Eigen::Success || !std::isfinite(x[0]))
    std::cerr << "floor: factorisation failed\n";
  return t1 - t0;
}

} // namespace benchmark_floor

#endif
