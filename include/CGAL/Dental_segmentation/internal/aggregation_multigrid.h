// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors
//
// Conjugate gradients preconditioned by smoothed-aggregation multigrid (Vanek, Mandel and Brezina,
// "Algebraic multigrid by smoothed aggregation for second and fourth order elliptic problems",
// Computing 56, 1996), for the field's large systems: the fill of a sparse direct factor of a
// mesh's Laplacian grows faster than the mesh (at 1.6M faces the factorisation was 3.6 s of the
// command's 6-7 s), the work of a multigrid cycle as the mesh.
#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_AGGREGATION_MULTIGRID_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_AGGREGATION_MULTIGRID_H

#include <CGAL/Dental_segmentation/internal/parallel.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// The solver of a symmetric positive definite sparse matrix with both triangles stored (as the
// field's restricted Laplacian is): compute() builds the hierarchy of coarser systems, solve()
// runs the preconditioned conjugate gradients to a relative residual. It runs on one thread, in
// a fixed order but for the products by the finest matrix, which run on several threads when
// `set_parallel(true)` (with TBB), each entry summed in the same order: the same system gives the
// same solution, bit for bit, with any number of threads.
//
// The hierarchy (the method's standard choices, none fitted to our scans): the strong connections
// of a node are those with |a_ij| >= theta sqrt(a_ii a_jj), theta = 0.08 on the finest level and
// halved on each coarser one (Vanek et al.); the aggregates are made greedily along the strong
// connections (a node whose strong neighbours are all free takes them; the nodes left join the
// aggregate of their strongest aggregated neighbour, or make one with their free neighbours);
// the tentative prolongator, 1 on each node's aggregate (the Laplacian's near-kernel, the
// constants), is smoothed by one damped Jacobi step of the filtered matrix (the weak connections
// lumped into its diagonal; damping 4/3 over Gershgorin's bound on its spectral radius); the coarse
// matrix is the Galerkin product P^T A P. Coarsening stops at 20,000 unknowns (by default), where
// the system is factored directly. The preconditioner is one V-cycle with a forward Gauss-Seidel sweep
// before the coarse correction and a backward one after (a symmetric preconditioner).
class Aggregation_multigrid
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::VectorXd Vector;

  // coarsening stops at `coarsest` unknowns (the coarsest system is factored directly)
  explicit Aggregation_multigrid(Eigen::Index coarsest = 20000) : m_coarsest(coarsest) {}
  void set_parallel(bool parallel) { m_parallel = parallel; }
  // the conjugate gradients stop at this residual, relative to the right-hand side's (at 1.6M
  // faces, 39 iterations, and the same labels as with a direct factor)
  static constexpr double tolerance = 1e-8;
  static constexpr int maximum_iterations = 1000;

  // builds the hierarchy of `a` (moved in, kept: the iterations multiply by it); false when a
  // diagonal entry is not positive or the coarsest factorisation fails (then `a` is not positive
  // definite)
  bool compute(Matrix a)
  {
    m_levels.clear();
    m_levels.emplace_back();
    m_levels.back().A = std::move(a);
    m_levels.back().A.makeCompressed();
    double theta = 0.08;
    while(true)
    {
      Level& l = m_levels.back();
      if(!inverse_diagonal(l))
        return false;
      if(l.A.rows() <= m_coarsest || m_levels.size() >= 20)
        break;
      Matrix P = smoothed_prolongator(l, theta);
      if(P.cols() == 0 || P.cols() * 10 > l.A.rows() * 9) // (hardly coarser: factored here)
        break;
      Level c;
      {
        const Matrix AP = l.A * P;
        l.R = P.transpose();
        c.A = l.R * AP;
      }
      c.A.makeCompressed();
      l.P = std::move(P);
      m_levels.push_back(std::move(c)); // (l is not used after this)
      theta *= 0.5;
    }
    m_coarse.compute(m_levels.back().A);
    return m_coarse.info() == Eigen::Success;
  }

  // x solves A x = b to a residual of at most `tolerance` times |b|, from x = 0; false when that
  // takes more than `maximum_iterations`, or the iterations break down (A is not positive definite)
  bool solve(const Vector& b, Vector& x) const
  {
    const Matrix& A = m_levels.front().A;
    const Eigen::Index n = A.rows();
    x.setZero(n);
    m_iterations = 0;
    const double bn = b.norm();
    if(n == 0 || bn == 0)
      return true;
    Vector r = b, z(n), p(n), q(n);
    cycle(0, r, z);
    p = z;
    double rz = r.dot(z);
    for(int k = 0; k < maximum_iterations; ++k)
    {
      multiply(A, p, q);
      const double pq = p.dot(q);
      if(!(pq > 0) || !std::isfinite(pq))
        return false;
      const double alpha = rz / pq;
      x += alpha * p;
      r -= alpha * q;
      m_iterations = k + 1;
      if(r.norm() <= tolerance * bn)
        return true;
      cycle(0, r, z);
      const double rz_next = r.dot(z);
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    return false;
  }

  // the matrix (the finest level's)
  const Matrix& matrix() const { return m_levels.front().A; }
  // the iterations of the last solve(), and the unknowns of each level (the finest first)
  int iterations() const { return m_iterations; }
  std::vector<Eigen::Index> level_sizes() const
  {
    std::vector<Eigen::Index> s;
    for(const Level& l : m_levels)
      s.push_back(l.A.rows());
    return s;
  }

private:
  struct Level
  {
    Matrix A;    // this level's matrix
    Matrix P, R; // the prolongator from the next coarser level, and its transpose
    Vector inverse_diagonal;
    // the cycle's right-hand side, solution and residual here (allocated once: fresh pages at
    // every cycle were a third of its time at 1.6M faces)
    mutable Vector b, x, r;
  };

  static bool inverse_diagonal(Level& l)
  {
    l.inverse_diagonal.setZero(l.A.rows());
    for(Eigen::Index i = 0; i < l.A.outerSize(); ++i)
    {
      double d = 0;
      for(Matrix::InnerIterator it(l.A, i); it; ++it)
        if(it.row() == i)
          d = it.value();
      if(!(d > 0) || !std::isfinite(d))
        return false;
      l.inverse_diagonal[i] = 1. / d;
    }
    return true;
  }

  // the smoothed prolongator of level l (columns: the aggregates); empty when a column of the
  // matrix has no diagonal entry. The filtered matrix is not built: its entries are read off the
  // level's matrix as they are needed
  static Matrix smoothed_prolongator(const Level& l, double theta)
  {
    const Matrix& A = l.A;
    const Eigen::Index n = A.rows();
    const double theta2 = theta * theta;
    const auto strong = [&](Eigen::Index r, Eigen::Index c, double a) {
      return r != c && a * a * l.inverse_diagonal[r] * l.inverse_diagonal[c] >= theta2;
    };
    // the filtered matrix's diagonal (the weak connections lumped into it), and Gershgorin's bound
    // on the spectral radius of D^-1 A with it
    Vector diagonal(n);
    double rho = 0;
    for(Eigen::Index c = 0; c < n; ++c)
    {
      double d = 0, off = 0;
      for(Matrix::InnerIterator it(A, c); it; ++it)
        if(strong(it.row(), c, it.value()))
          off += std::abs(it.value());
        else
          d += it.value();
      if(!(d > 0)) // (a node without a strong neighbour keeps its diagonal)
        d = 1. / l.inverse_diagonal[c];
      diagonal[c] = d;
      rho = (std::max)(rho, 1. + off / d);
    }
    // the aggregates, along the strong connections
    std::vector<Eigen::Index> aggregate(std::size_t(n), -1);
    Eigen::Index count = 0;
    for(Eigen::Index i = 0; i < n; ++i)
    {
      if(aggregate[std::size_t(i)] >= 0)
        continue;
      bool free = true;
      for(Matrix::InnerIterator it(A, i); it && free; ++it)
        free = !strong(it.row(), i, it.value()) || aggregate[std::size_t(it.row())] < 0;
      if(!free)
        continue;
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(strong(it.row(), i, it.value()))
          aggregate[std::size_t(it.row())] = count;
      aggregate[std::size_t(i)] = count++;
    }
    // (the nodes left join the aggregate of their strongest neighbour aggregated so far, as
    // the first pass left them, so that this pass's order does not matter)
    const std::vector<Eigen::Index> first(aggregate);
    for(Eigen::Index i = 0; i < n; ++i)
    {
      if(first[std::size_t(i)] >= 0)
        continue;
      double strongest = 0;
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(strong(it.row(), i, it.value()) && first[std::size_t(it.row())] >= 0 && std::abs(it.value()) > strongest)
        {
          strongest = std::abs(it.value());
          aggregate[std::size_t(i)] = first[std::size_t(it.row())];
        }
    }
    for(Eigen::Index i = 0; i < n; ++i)
    {
      if(aggregate[std::size_t(i)] >= 0)
        continue;
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(strong(it.row(), i, it.value()) && aggregate[std::size_t(it.row())] < 0)
          aggregate[std::size_t(it.row())] = count;
      aggregate[std::size_t(i)] = count++;
    }
    // P = (I - omega D^-1 A_filtered) P0, row by row (column j of P0 is the indicator of
    // aggregate j; A symmetric: row i is column i), in compressed rows
    const double omega = 4. / (3. * rho);
    typedef Eigen::SparseMatrix<double, Eigen::RowMajor> Row_matrix;
    std::vector<int> outer(std::size_t(n) + 1, 0), inner;
    std::vector<double> values;
    inner.reserve(std::size_t(4 * n));
    values.reserve(std::size_t(4 * n));
    std::vector<std::pair<int, double> > row;
    for(Eigen::Index i = 0; i < n; ++i)
    {
      const double s = omega / diagonal[i];
      row.clear();
      row.emplace_back(int(aggregate[std::size_t(i)]), 1. - s * diagonal[i]);
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(strong(it.row(), i, it.value()))
          row.emplace_back(int(aggregate[std::size_t(it.row())]), -s * it.value());
      std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for(std::size_t k = 0; k < row.size(); ++k)
      {
        if(k > 0 && row[k].first == row[k - 1].first)
          values.back() += row[k].second;
        else
        {
          inner.push_back(row[k].first);
          values.push_back(row[k].second);
        }
      }
      outer[std::size_t(i) + 1] = int(inner.size());
    }
    const Eigen::Map<const Row_matrix> P(n, count, Eigen::Index(inner.size()), outer.data(), inner.data(), values.data());
    Matrix column_major(P);
    column_major.prune(0.);
    return column_major;
  }

  // one V-cycle on level k from x = 0
  void cycle(std::size_t k, const Vector& b, Vector& x) const
  {
    if(k + 1 == m_levels.size())
    {
      x = m_coarse.solve(b);
      return;
    }
    const Level& l = m_levels[k];
    const Level& c = m_levels[k + 1];
    sweep_from_zero(l, b, x);
    if(k == 0)
      multiply(l.A, x, l.r);
    else
      l.r.noalias() = l.A * x;
    l.r = b - l.r;
    c.b.noalias() = l.R * l.r;
    cycle(k + 1, c.b, c.x);
    x.noalias() += l.P * c.x;
    backward_sweep(l, b, x);
  }

  // y = A x for the symmetric A, each entry of y summed along its column (its row) on its own:
  // in parallel when asked, the same sums either way
  void multiply(const Matrix& A, const Vector& x, Vector& y) const
  {
    y.resize(A.rows());
    parallel_for_index(std::size_t(A.rows()), m_parallel, [&](std::size_t i) {
      double sum = 0;
      for(Matrix::InnerIterator it(A, Eigen::Index(i)); it; ++it)
        sum += it.value() * x[it.row()];
      y[Eigen::Index(i)] = sum;
    }, 4096);
  }

  // the forward sweep from x = 0 (only the entries before the diagonal are read)
  static void sweep_from_zero(const Level& l, const Vector& b, Vector& x)
  {
    const Matrix& A = l.A;
    const Eigen::Index n = A.rows();
    x.resize(n);
    for(Eigen::Index i = 0; i < n; ++i)
    {
      double sum = b[i];
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(it.row() < i)
          sum -= it.value() * x[it.row()];
      x[i] = sum * l.inverse_diagonal[i];
    }
  }

  // a Gauss-Seidel sweep in decreasing order (A symmetric: column i holds row i)
  static void backward_sweep(const Level& l, const Vector& b, Vector& x)
  {
    const Matrix& A = l.A;
    for(Eigen::Index i = A.rows() - 1; i >= 0; --i)
    {
      double sum = b[i];
      for(Matrix::InnerIterator it(A, i); it; ++it)
        if(it.row() != i)
          sum -= it.value() * x[it.row()];
      x[i] = sum * l.inverse_diagonal[i];
    }
  }

  Eigen::Index m_coarsest;
  bool m_parallel = false;
  std::vector<Level> m_levels;
  Eigen::SimplicialLDLT<Matrix> m_coarse;
  mutable int m_iterations = 0;
};

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_AGGREGATION_MULTIGRID_H
