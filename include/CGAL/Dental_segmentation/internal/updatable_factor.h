// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_UPDATABLE_FACTOR_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_UPDATABLE_FACTOR_H

// The harmonic field's system with Dirichlet conditions, factored once and then modified in place
// when a vertex becomes constrained or free: SuiteSparse CHOLMOD's simplicial LDL' factorisation
// and its row deletion and addition (rank-2 updates, Davis and Hager), which the paper cites for
// its precompute / update split.
//
// The matrix is over all the vertices of the components that hold a constraint: a free vertex's
// row is the Laplacian's, without its couplings to constrained vertices (they go to the right-hand
// side); a constrained vertex's row and column are the identity's. Constraining a vertex is then
// cholmod_rowdel() (its row and column become the identity's), freeing one cholmod_rowadd() with
// its Laplacian column restricted to the free vertices. The ordering and the symbolic factor are
// those of the whole Laplacian, so that any set of free vertices fits in them.

#include <CGAL/Dental_segmentation/Error.h>

#include <Eigen/Sparse>

#include <cholmod.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

class Updatable_factor
{
public:
  /// factors `laplacian` (symmetric, n x n, the whole system's pattern) with the rows and
  /// columns of the vertices where `constrained` is true replaced by the identity's.
  /// \throws Error when CHOLMOD fails (not positive definite, out of memory).
  Updatable_factor(const Eigen::SparseMatrix<double>& laplacian, const std::vector<char>& constrained)
    : m_n(std::size_t(laplacian.rows())), m_laplacian(laplacian), m_constrained(constrained)
  {
    cholmod_start(&m_common);
    m_common.supernodal = CHOLMOD_SIMPLICIAL; // the modification routines need a simplicial LDL'
    m_common.final_ll = false;
    m_common.print = 0;
    m_common.nmethods = 1; // AMD only: the analysis is part of every factorisation's time
    m_common.method[0].ordering = CHOLMOD_AMD;
    m_common.postorder = true;
    cholmod_sparse* A = augmented();
    m_factor = cholmod_analyze(A, &m_common);
    if(m_factor == nullptr || !cholmod_factorize(A, m_factor, &m_common) || m_common.status != CHOLMOD_OK)
    {
      cholmod_free_sparse(&A, &m_common);
      release();
      throw Error("Harmonic_field: the CHOLMOD factorisation failed (the system is not positive definite)");
    }
    cholmod_free_sparse(&A, &m_common);
    m_position.assign(m_n, 0);
    const int* perm = static_cast<const int*>(m_factor->Perm);
    for(std::size_t k = 0; k < m_n; ++k)
      m_position[std::size_t(perm[k])] = k;
  }
  Updatable_factor(const Updatable_factor&) = delete;
  Updatable_factor& operator=(const Updatable_factor&) = delete;
  ~Updatable_factor() { release(); }

  std::size_t size() const { return m_n; }
  bool is_constrained(std::size_t i) const { return m_constrained[i] != 0; }

  /// makes vertex `i` constrained: its row and column become the identity's.
  void constrain(std::size_t i)
  {
    if(m_constrained[i])
      return;
    if(!cholmod_rowdel(m_position[i], nullptr, m_factor, &m_common))
      throw Error("Harmonic_field: CHOLMOD's row deletion failed");
    m_constrained[i] = 1;
  }

  /// makes vertex `i` free: its row and column become the Laplacian's, without the couplings to
  /// constrained vertices.
  void free(std::size_t i)
  {
    if(!m_constrained[i])
      return;
    // the column in the factor's (permuted) order
    std::vector<std::pair<int, double> > entries;
    for(Eigen::SparseMatrix<double>::InnerIterator it(m_laplacian, int(i)); it; ++it)
    {
      const std::size_t j = std::size_t(it.row());
      if(j == i || !m_constrained[j])
        entries.push_back({int(m_position[j]), it.value()});
    }
    cholmod_sparse* R = cholmod_allocate_sparse(m_n, 1, entries.size(), true, true, 0, CHOLMOD_REAL, &m_common);
    if(R == nullptr)
      throw Error("Harmonic_field: out of memory in CHOLMOD");
    std::sort(entries.begin(), entries.end());
    int* Rp = static_cast<int*>(R->p);
    int* Ri = static_cast<int*>(R->i);
    double* Rx = static_cast<double*>(R->x);
    Rp[0] = 0;
    Rp[1] = int(entries.size());
    for(std::size_t k = 0; k < entries.size(); ++k)
    {
      Ri[k] = entries[k].first;
      Rx[k] = entries[k].second;
    }
    const bool ok = cholmod_rowadd(m_position[i], R, m_factor, &m_common) != 0;
    cholmod_free_sparse(&R, &m_common);
    if(!ok)
      throw Error("Harmonic_field: CHOLMOD's row addition failed");
    m_constrained[i] = 0;
  }

  /// solves the system for the right-hand side `b` (size n) into `x`.
  void solve(const std::vector<double>& b, std::vector<double>& x)
  {
    cholmod_dense* B = cholmod_allocate_dense(m_n, 1, m_n, CHOLMOD_REAL, &m_common);
    if(B == nullptr)
      throw Error("Harmonic_field: out of memory in CHOLMOD");
    std::copy(b.begin(), b.end(), static_cast<double*>(B->x));
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, m_factor, B, &m_common);
    cholmod_free_dense(&B, &m_common);
    if(X == nullptr)
      throw Error("Harmonic_field: the CHOLMOD solve failed");
    const double* xv = static_cast<const double*>(X->x);
    x.assign(xv, xv + m_n);
    cholmod_free_dense(&X, &m_common);
  }

private:
  // the matrix to factor, in CHOLMOD's form: the Laplacian's pattern (its lower triangle), with
  // the constrained rows and columns the identity's (explicit zeros off the diagonal)
  cholmod_sparse* augmented()
  {
    std::size_t nnz = 0;
    for(int col = 0; col < m_laplacian.outerSize(); ++col)
      for(Eigen::SparseMatrix<double>::InnerIterator it(m_laplacian, col); it; ++it)
        nnz += it.row() >= col ? 1 : 0;
    cholmod_sparse* A = cholmod_allocate_sparse(m_n, m_n, nnz, true, true, -1, CHOLMOD_REAL, &m_common);
    if(A == nullptr)
      throw Error("Harmonic_field: out of memory in CHOLMOD");
    int* Ap = static_cast<int*>(A->p);
    int* Ai = static_cast<int*>(A->i);
    double* Ax = static_cast<double*>(A->x);
    std::size_t k = 0;
    for(int col = 0; col < m_laplacian.outerSize(); ++col)
    {
      Ap[col] = int(k);
      for(Eigen::SparseMatrix<double>::InnerIterator it(m_laplacian, col); it; ++it)
      {
        if(it.row() < col)
          continue;
        const bool diagonal = it.row() == col;
        const bool fixed = m_constrained[std::size_t(col)] || m_constrained[std::size_t(it.row())];
        Ai[k] = int(it.row());
        Ax[k] = fixed ? (diagonal ? 1. : 0.) : it.value();
        ++k;
      }
    }
    Ap[m_n] = int(k);
    return A;
  }

  void release()
  {
    if(m_factor != nullptr)
      cholmod_free_factor(&m_factor, &m_common);
    cholmod_finish(&m_common);
  }

  std::size_t m_n;
  Eigen::SparseMatrix<double> m_laplacian;
  std::vector<char> m_constrained;
  std::vector<std::size_t> m_position; // vertex -> its row in the factor
  cholmod_common m_common;
  cholmod_factor* m_factor = nullptr;
};

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_UPDATABLE_FACTOR_H
