// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_HARMONIC_FIELD_H
#define CGAL_DENTAL_SEGMENTATION_HARMONIC_FIELD_H

/// \file Harmonic_field.h
/// A harmonic field on a triangle mesh with value constraints (Liao et al. 2015, eq. 4-6), with a
/// precompute (factor) and an update (solve) step.

#include <CGAL/Dental_segmentation/Concavity_aware_cotangent_weights.h>
#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/internal/aggregation_multigrid.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/use.h>

#include <Eigen/Sparse>
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
#include <Eigen/CholmodSupport>
#include <CGAL/Dental_segmentation/internal/updatable_factor.h>
#endif
#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/// \ingroup PkgDentalSegmentationHarmonicField
/// How the value constraints enter the linear system. With L the weighted Laplacian (L_ii = sum
/// of the weights around i, L_ij = -w_ij), S the diagonal selector of the constrained vertices, b
/// their values and w the constraint weight:
enum class Constraint_form
{
  /// `(L + w^2 S) x = w^2 S b`, the penalty form of Xu et al. 2009: symmetric positive definite,
  /// as sparse as L; constraints are met up to O(1/w^2) relative to the weights.
  PENALTY,
  /// the paper's soft least squares `[L; wC] x ~ [0; w b]` through its normal equations
  /// `(L^T L + w^2 S) x = w^2 S b`: a 2-ring stencil, slower, and, since it minimises |Lx|^2
  /// instead of solving Lx = 0 at free vertices, a slightly different field.
  SOFT_LEAST_SQUARES,
  /// Dirichlet conditions: the constrained vertices are eliminated and
  /// `L_ff x_f = -L_fc b` is solved; constraints are met exactly.
  HARD
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// Eigen's SimplicialLDLT (lower triangle, AMD ordering) that can also factor a matrix it may
// free: compute_and_free() orders and permutes the matrix as compute() does (the same factor, bit
// for bit: AMD on the lower triangle's symmetric pattern, without the sum with its transpose that
// compute() forms first, 2.5 ms of 16 at 40k unknowns), then frees it before the factor is
// allocated, so that the two are never held at once (at 1.6M faces: 67 MB of matrix beside 350 MB
// of factor). Given an elimination order of the unknowns (`order[k]`: the row eliminated k-th), it
// uses that instead of AMD's.
class Simplicial_LDLT_freeing : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >
{
public:
  void compute_and_free(Eigen::SparseMatrix<double>& a, const std::vector<int>& order = std::vector<int>())
  {
#if EIGEN_VERSION_AT_LEAST(3, 4, 90)
    // (the protected steps below changed their signatures after Eigen 3.4: factored as compute()
    // does, with AMD's order, the matrix freed after)
    CGAL_USE(order);
    compute(a);
    a.resize(0, 0);
    a.data().squeeze();
#else
    eigen_assert(a.rows() == a.cols());
    const Eigen::Index size = a.cols();
    if(Eigen::Index(order.size()) == size)
    {
      m_Pinv.resize(size);
      for(Eigen::Index k = 0; k < size; ++k)
        m_Pinv.indices()[k] = StorageIndex(order[std::size_t(k)]);
    }
    else
    {
      Eigen::AMDOrdering<StorageIndex> ordering;
      ordering(a.template selfadjointView<Eigen::Lower>(), m_Pinv);
    }
    if(m_Pinv.size() > 0)
      m_P = m_Pinv.inverse();
    else
      m_P.resize(0);
    CholMatrixType ap(size, size);
    ap.template selfadjointView<Eigen::Upper>() = a.template selfadjointView<Eigen::Lower>().twistedBy(m_P);
    a.resize(0, 0);
    a.data().squeeze();
    analyzePattern_preordered(ap, true);
    this->template factorize_preordered<true>(ap);
#endif
  }
};

// the solvers of the package: models of CGAL's `SparseLinearAlgebraWithFactorTraits_d` with the
// solver above (as `CGAL::Eigen_solver_traits` with `Eigen::SimplicialLDLT`), and
// factor_and_free(). A system of `MultigridFrom` unknowns or more is solved instead by conjugate
// gradients preconditioned with smoothed-aggregation multigrid (internal/aggregation_multigrid.h):
// "factor" builds the hierarchy, which keeps the matrix (with the coarser levels some 0.15 GB by
// their entries at 1.6M faces, against 0.35 GB of factor), and each solve iterates to a relative
// residual of 1e-8.
template <std::size_t MultigridFrom>
class Field_solver
{
public:
  typedef Simplicial_LDLT_freeing Solver;
  static constexpr std::size_t multigrid_from = MultigridFrom; // systems of this many unknowns or more iterate
  typedef double NT;
  typedef CGAL::Eigen_vector<double> Vector;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;

  Solver& solver() { return *m_solver; }
  bool factor(const Matrix& A, NT& D)
  {
    D = 1;
    if(use_multigrid(A.eigen_object()))
      return build_multigrid(Eigen::SparseMatrix<double>(A.eigen_object()));
    m_multigrid.reset();
    m_solver->compute(A.eigen_object());
    m_factored = m_solver->info() == Eigen::Success;
    return m_factored;
  }
  // factors `A` and frees it (it is empty on return); `order`, when not empty, is the order in
  // which the factor eliminates the unknowns (not used by the multigrid)
  bool factor_and_free(Eigen::SparseMatrix<double>& A, const std::vector<int>& order = std::vector<int>())
  {
    if(use_multigrid(A))
    {
      Eigen::SparseMatrix<double> a;
      a.swap(A);
      return build_multigrid(std::move(a));
    }
    m_multigrid.reset();
    m_solver->compute_and_free(A, order);
    m_factored = m_solver->info() == Eigen::Success;
    return m_factored;
  }
  bool linear_solver(const Vector& B, Vector& X)
  {
    CGAL_precondition(m_factored);
    if(m_multigrid)
    {
      Eigen::VectorXd x;
      if(m_multigrid->solve(B.eigen_object(), x))
      {
        X = x;
        return true;
      }
      // (not converged: a system that the multigrid does not suit, such as the soft form's 2-ring
      // one, is factored after all)
      Eigen::SparseMatrix<double> a = m_multigrid->matrix();
      m_multigrid.reset();
      m_solver->compute_and_free(a);
      if(m_solver->info() != Eigen::Success)
        return false;
    }
    X = m_solver->solve(B);
    return m_solver->info() == Eigen::Success;
  }
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    return factor(A, D) && linear_solver(B, X);
  }
  // whether the multigrid's products by the system's matrix run on several threads (the same
  // solution either way)
  void set_parallel(bool parallel) { m_parallel = parallel; }

private:
  static bool use_multigrid(const Eigen::SparseMatrix<double>& A) { return std::size_t(A.rows()) >= MultigridFrom; }
  bool build_multigrid(Eigen::SparseMatrix<double> A)
  {
    m_solver = std::make_shared<Solver>(); // (a factor made before is freed)
    m_multigrid = std::make_shared<Aggregation_multigrid>();
    m_multigrid->set_parallel(m_parallel);
    m_factored = m_multigrid->compute(std::move(A));
    return m_factored;
  }
  std::shared_ptr<Solver> m_solver = std::make_shared<Solver>();
  std::shared_ptr<Aggregation_multigrid> m_multigrid;
  bool m_parallel = false;
  bool m_factored = false;
};

// the systems from which the default solver iterates instead of factoring: at 160k unknowns (a
// 400k-face scan) both take 0.39 s, at 640k (1.6M faces) the factor 3.5-3.9 s and the multigrid
// 2.1 s (2026-12-25)
constexpr std::size_t multigrid_unknowns = 200000;
typedef Field_solver<multigrid_unknowns> Default_field_solver;
template <typename T>
struct Is_field_solver : std::false_type
{
};
template <std::size_t M>
struct Is_field_solver<Field_solver<M> > : std::true_type
{
};
} // namespace internal
/// \endcond

/// \ingroup PkgDentalSegmentationHarmonicField
/// Eigen's `SimplicialLDLT` (AMD ordering) for every system, a model of CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d` as `CGAL::Eigen_solver_traits` is. `Harmonic_field`
/// frees its system's matrix once it is permuted, before the factor is made.
typedef internal::Field_solver<std::size_t(-1)> Simplicial_LDLT_field_solver;

/// \ingroup PkgDentalSegmentationHarmonicField
/// The default solver of `Harmonic_field`: as `Simplicial_LDLT_field_solver` for a system of
/// fewer than 200,000 unknowns (a scan of up to about 500k faces); a larger one is solved by
/// conjugate gradients preconditioned with smoothed-aggregation algebraic multigrid (Vanek,
/// Mandel and Brezina 1996) to a residual of 1e-8 of the right-hand side's (and factored after
/// all when that does not converge in 1000 iterations), the same solution bit for bit at every run
/// and with any number of threads: the fill of a direct factor grows faster than the mesh, a
/// multigrid cycle's work as the mesh. On the real 100k-face scan subdivided to 1.6M faces (640k
/// unknowns) the field takes 2.1 s instead of 3.7 s, with the same labels. A change of the
/// constraint values alone keeps the hierarchy but iterates again (1.2 s there, against 0.08 s
/// for a solve with the factor): for many value changes on such a mesh,
/// `Simplicial_LDLT_field_solver` is the faster choice.
typedef internal::Default_field_solver Default_field_solver;

#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgDentalSegmentationHarmonicField
/// SuiteSparse CHOLMOD's supernodal Cholesky factorisation through `CGAL::Eigen_solver_traits`
/// (Debian `libsuitesparse-dev`). Available when `CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD` is defined
/// before the header is included and the program links `cholmod` (the package's CMake does both
/// when it finds CHOLMOD, unless `DENTAL_SEGMENTATION_WITH_CHOLMOD` is `OFF`). With Debian's
/// reference BLAS it is slower than the default on these systems.
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
    Cholmod_field_solver;

/// \ingroup PkgDentalSegmentationHarmonicField
/// SuiteSparse CHOLMOD's simplicial LDL' factorisation, modified in place when the *set* of
/// constrained vertices changes (row deletion and addition, rank-2 updates) instead of factored
/// again: a new or removed constraint costs about a tenth of a millisecond more than a solve. For
/// the `HARD` constraint form (with the others it solves as `Default_field_solver` does). The
/// first factorisation is `Default_field_solver`'s (`SimplicialLDLT`'s, faster, and enough when
/// nothing is corrected; the multigrid's for the largest systems); the first change of the
/// constrained set, `Harmonic_field::prepare_updates()`, or an `update()` after
/// `Harmonic_field::release_factorization()`, builds CHOLMOD's factor, which later changes modify;
/// after `Harmonic_field::maximum_updates` modifications it is factored again. Available with
/// CHOLMOD, as `Cholmod_field_solver`; `Segmentation`'s default then.
struct Cholmod_updatable_field_solver
{
};
#endif

/// \ingroup PkgDentalSegmentationHarmonicField
/// The solver `Segmentation` uses by default: `Cholmod_updatable_field_solver` when the package is
/// built with CHOLMOD (corrections change its factor in place, once it is built), else
/// `Default_field_solver`.
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
typedef Cholmod_updatable_field_solver Default_segmentation_field_solver;
#else
typedef Default_field_solver Default_segmentation_field_solver;
#endif

/// \cond SKIP_IN_MANUAL
namespace internal {
template <typename SolverTraits>
struct Is_updatable_solver : std::false_type
{
};
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
template <>
struct Is_updatable_solver<Cholmod_updatable_field_solver> : std::true_type
{
};
#endif
// the solver of the factored system: the updatable one's non-HARD forms factor with the default
template <typename SolverTraits>
using Factoring_solver = typename std::conditional<Is_updatable_solver<SolverTraits>::value, Default_field_solver,
                                                   SolverTraits>::type;
} // namespace internal
/// \endcond

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief A harmonic field on a triangle mesh with value constraints.

  Built once from a mesh, it assembles the Laplacian of the weights `WeightTraits` gives. Then
  constraints are added, removed or changed, `precompute()` factors the system for the current
  set of constrained vertices, and `update()` solves for the current values and writes the field
  into a vertex property map. Changing only constraint *values* re-uses the factorisation (the
  paper's "update", Fig. 9); changing the *set* of constrained vertices re-factors at the next
  `update()`.

  Connected components of the mesh that hold no constraint have no defined field: they are left
  out of the system and get `unconstrained_value` (default 0); `number_of_unconstrained_vertices()`
  says how many vertices that is.

  \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
  \tparam WeightTraits a model of `HarmonicFieldWeights`
  \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d` whose matrix is
          `CGAL::Eigen_sparse_matrix<double>`; the default is `Default_field_solver` (Eigen's
          `SimplicialLDLT`, as `CGAL::Eigen_solver_traits` gives it, freeing the matrix before the
          factor is made; multigrid conjugate gradients from 200,000 unknowns)
  \tparam VertexPointMap a readable vertex point map
*/
template <typename TriangleMesh,
          typename WeightTraits = Concavity_aware_cotangent_weights<>,
          typename SolverTraits = internal::Default_field_solver,
          typename VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>
class Harmonic_field
{
public:
  /// vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /*!
    builds the field's Laplacian on `mesh`, which must outlive the field.

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{the points of the mesh's vertices}
        \cgalParamType{`VertexPointMap`} \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
      \cgalParamNEnd
      \cgalParamNBegin{constraint_form}
        \cgalParamDescription{how the constraints enter the system: exact (`HARD`), a penalty, or the paper's soft least squares (see the user manual)}
        \cgalParamType{`Constraint_form`} \cgalParamDefault{`Constraint_form::HARD`}
      \cgalParamNEnd
      \cgalParamNBegin{constraint_weight}
        \cgalParamDescription{w of the penalty and soft forms}
        \cgalParamType{`double`} \cgalParamDefault{1000}
      \cgalParamNEnd
      \cgalParamNBegin{unconstrained_value}
        \cgalParamDescription{the field on components without a constraint}
        \cgalParamType{`double`} \cgalParamDefault{0}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws Parameter_error when `mesh` is not a triangle mesh, has a coordinate that is not
    finite, or a parameter is out of range.
  */
  template <typename NamedParameters = parameters::Default_named_parameters>
  explicit Harmonic_field(const TriangleMesh& mesh, const WeightTraits& weights = WeightTraits(),
                          const NamedParameters& np = parameters::default_values())
    : m_mesh(mesh),
      m_vpm(parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                         get_const_property_map(CGAL::vertex_point, mesh))),
      m_form(parameters::choose_parameter(parameters::get_parameter(np, internal_np::constraint_form),
                                          Constraint_form::HARD)),
      m_w(parameters::choose_parameter(parameters::get_parameter(np, internal_np::constraint_weight), 1000.)),
      m_unconstrained_value(parameters::choose_parameter(
          parameters::get_parameter(np, internal_np::unconstrained_value), 0.)),
      m_index(get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh))
  {
    if(!CGAL::is_triangle_mesh(mesh))
      throw Parameter_error("Harmonic_field: the mesh must be a triangle mesh");
    if(!(m_w > 0.) || !std::isfinite(m_w))
      throw Parameter_error("Harmonic_field: the constraint weight must be positive");
    std::size_t n = 0;
    for(vertex_descriptor v : vertices(mesh))
    {
      const auto& p = get(m_vpm, v);
      if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
         !std::isfinite(CGAL::to_double(p.z())))
        throw Parameter_error("Harmonic_field: vertex " + std::to_string(n) + " has a coordinate that is not finite");
      put(m_index, v, n++);
      m_vertices.push_back(v);
    }
    const std::vector<double> w = weights.edge_weights(mesh, m_vpm);
    std::vector<Eigen::Triplet<double> > triplets;
    std::vector<double> diagonal(n, 0.);
    boost::disjoint_sets_with_storage<> sets(n);
    std::size_t k = 0;
    for(auto e : edges(mesh))
    {
      const std::size_t i = get(m_index, source(halfedge(e, mesh), mesh));
      const std::size_t j = get(m_index, target(halfedge(e, mesh), mesh));
      const double wij = w.at(k++);
      if(!(wij > 0.) || !std::isfinite(wij))
        throw Parameter_error("Harmonic_field: the weights must be positive and finite (edge " +
                              std::to_string(k - 1) + " has " + std::to_string(wij) + ")");
      triplets.emplace_back(int(i), int(j), -wij);
      triplets.emplace_back(int(j), int(i), -wij);
      diagonal[i] += wij;
      diagonal[j] += wij;
      sets.union_set(i, j);
    }
    for(std::size_t i = 0; i < n; ++i)
      triplets.emplace_back(int(i), int(i), diagonal[i]);
    m_L.resize(int(n), int(n));
    m_L.setFromTriplets(triplets.begin(), triplets.end());
    m_component.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      m_component[i] = sets.find_set(i);
    m_value.assign(n, 0.);
    m_slot.assign(n, -1);
  }

  /// \name Constraints
  /// @{

  /// constrains `v` to `value`, in [0, 1] (the paper uses 0, 0.5 and 1); replaces an earlier
  /// constraint of `v` (a value change: no new factorisation).
  /// \throws Parameter_error when `value` is not in [0, 1].
  void add_constraint(vertex_descriptor v, double value)
  {
    if(!(value >= 0. && value <= 1.))
      throw Parameter_error("Harmonic_field::add_constraint(): the value must be in [0, 1] (got " +
                            std::to_string(value) + ")");
    const std::size_t i = get(m_index, v);
    if(m_slot[i] < 0)
    {
      m_slot[i] = static_cast<long>(m_constrained.size());
      m_constrained.push_back(i);
      m_set_changed = true;
    }
    m_value[i] = value;
  }
  /// removes the constraint of `v`, if any.
  void remove_constraint(vertex_descriptor v)
  {
    const std::size_t i = get(m_index, v);
    if(m_slot[i] < 0)
      return;
    const std::size_t last = m_constrained.back();
    m_constrained[std::size_t(m_slot[i])] = last;
    m_slot[last] = m_slot[i];
    m_constrained.pop_back();
    m_slot[i] = -1;
    m_set_changed = true;
  }
  /// removes all constraints.
  void clear_constraints()
  {
    if(!m_constrained.empty())
      m_set_changed = true;
    for(std::size_t i : m_constrained)
      m_slot[i] = -1;
    m_constrained.clear();
  }
  /// the number of constrained vertices.
  std::size_t number_of_constraints() const { return m_constrained.size(); }
  /// @}

  /// \name Solving
  /// @{

  /// factors the system for the current set of constrained vertices.
  /// \throws Error when there is no constraint or the factorisation fails.
  void precompute()
  {
    if(m_constrained.empty())
      throw Error("Harmonic_field::precompute(): no constraint: the field is undefined");
    const std::size_t n = m_vertices.size();
    // vertices of components holding a constraint
    std::vector<bool> constrained_component(n, false);
    for(std::size_t c : m_constrained)
      constrained_component[m_component[c]] = true;
    m_row.assign(n, -1);
    m_unknowns.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(constrained_component[m_component[i]] &&
         (m_form != Constraint_form::HARD || m_slot[i] < 0))
      {
        m_row[i] = static_cast<long>(m_unknowns.size());
        m_unknowns.push_back(i);
      }
    m_number_of_unconstrained = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(!constrained_component[m_component[i]])
        ++m_number_of_unconstrained;

#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
    // the updatable factor from the second factorisation on (the first is SimplicialLDLT's, faster
    // when no correction follows)
    if(updatable() && (m_factorizations > 0 || m_prepare_updates))
    {
      // every vertex of a constrained component, the constrained ones with identity rows
      m_active.assign(n, -1);
      m_active_vertices.clear();
      for(std::size_t i = 0; i < n; ++i)
        if(constrained_component[m_component[i]])
        {
          m_active[i] = static_cast<long>(m_active_vertices.size());
          m_active_vertices.push_back(i);
        }
      const Eigen::SparseMatrix<double> La = restricted_laplacian(m_active, m_active_vertices.size());
      std::vector<char> fixed(m_active_vertices.size(), 0);
      for(std::size_t c : m_constrained)
        fixed[std::size_t(m_active[c])] = 1;
      m_updatable.reset(new internal::Updatable_factor(La, fixed));
      m_updates_since_factor = 0;
      m_set_changed = false;
      m_factored = true;
      ++m_factorizations;
      return;
    }
#endif
    const int m = int(m_unknowns.size());
    Eigen::SparseMatrix<double> A(m, m);
    if(m > 0)
    {
      std::vector<Eigen::Triplet<double> > t;
      const double w2 = m_w * m_w;
      // L restricted to the unknowns
      const Eigen::SparseMatrix<double> Lr = restricted_laplacian(m_row, std::size_t(m));
      if(m_form == Constraint_form::SOFT_LEAST_SQUARES)
        A = Lr.transpose() * Lr;
      else
        A = Lr;
      if(m_form != Constraint_form::HARD)
      {
        Eigen::SparseMatrix<double> S(m, m);
        std::vector<Eigen::Triplet<double> > st;
        for(std::size_t c : m_constrained)
          st.emplace_back(int(m_row[c]), int(m_row[c]), w2);
        S.setFromTriplets(st.begin(), st.end());
        A += S;
      }
      A.makeCompressed();
    }
    // with the package's solvers the matrix is not copied and is freed once permuted, before the
    // factor is made (held beside it, matrix and copy were a sixth of the peak memory at 1.6M
    // faces): the factor alone solves. Another solver keeps its copy (it may refer to it).
    constexpr bool default_solver = internal::Is_field_solver<Solver>::value;
    m_solver = Solver();
    if constexpr(default_solver)
      m_solver.set_parallel(m_parallel);
    bool factored = true;
    if constexpr(default_solver)
    {
      if(m > 0)
        factored = m_solver.factor_and_free(A, elimination_order_of_unknowns());
    }
    else
    {
      m_A = typename Solver::Matrix(A);
      double D = 0;
      if(m > 0)
        factored = m_solver.factor(m_A, D);
    }
    if(!factored)
      throw Error("Harmonic_field::precompute(): the factorisation failed (the system is not positive definite)");
    m_set_changed = false;
    m_factored = true;
    ++m_factorizations;
  }

  /*!
    solves for the current constraint values and writes the field into `field` (a writable vertex
    property map with value type `double`). Calls `precompute()` first when the set of
    constrained vertices changed since the last factorisation, or the factorisation was released.
    \throws Error as `precompute()`, and when the solve fails or gives a value that is not finite.
  */
  template <typename VertexFieldMap>
  void update(VertexFieldMap field)
  {
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
    // the updatable factor once built, or to be built: from the second factorisation on (after a
    // change of the constrained set, or when the first factor was released)
    if(updatable() && (m_updatable || (m_factorizations > 0 && (m_set_changed || !m_factored))))
    {
      update_updatable(field);
      return;
    }
#endif
    if(!m_factored || m_set_changed)
      precompute();
    const std::size_t n = m_vertices.size();
    const int m = int(m_unknowns.size());
    typename Solver::Vector b(m), x(m);
    for(int r = 0; r < m; ++r)
      b[r] = 0.;
    const double w2 = m_w * m_w;
    if(m_form == Constraint_form::HARD)
    {
      // b = -L_fc x_c, each row's terms in increasing order of the constrained vertex (the rows
      // on several threads when parallel: the same sums)
      internal::parallel_for_index(
          std::size_t(m), m_parallel, [&](std::size_t r) { b[int(r)] = minus_constrained_terms(m_unknowns[r]); },
          rhs_grain);
    }
    else
      for(std::size_t c : m_constrained)
        b[m_row[c]] = w2 * m_value[c];
    if(m > 0 && !m_solver.linear_solver(b, x))
      throw Error("Harmonic_field::update(): the solve failed");
    for(std::size_t i = 0; i < n; ++i)
    {
      double value = m_unconstrained_value;
      if(m_row[i] >= 0)
        value = x[m_row[i]];
      else if(m_form == Constraint_form::HARD && m_slot[i] >= 0)
        value = m_value[i];
      if(!std::isfinite(value))
        throw Error("Harmonic_field::update(): the solution is not finite (degenerate mesh or weights)");
      put(field, m_vertices[i], value);
    }
  }
  /// @}

  /// whether `update()` assembles the right-hand side of the system (its rows), and
  /// `Default_field_solver`'s multigrid multiplies by the system's matrix (each row summed on its
  /// own), on several threads (with TBB; without it, on one). The field is the same either way.
  /// Default `false`; `segment_teeth()` sets it unless it runs with `CGAL::Sequential_tag`. The vertex field map
  /// is written on one thread.
  void set_parallel(bool parallel) { m_parallel = parallel; }
  /// see `set_parallel()`
  bool parallel() const { return m_parallel; }

  /// frees the factorisation that `precompute()` made with the solver of `SolverTraits` (with
  /// the default solver about 12 bytes per entry of the factor: 350 MB at 1.6M faces); the next
  /// `update()` factors again. The factor that `Cholmod_updatable_field_solver` modifies in place,
  /// when it is built, is kept (and solves); so is the copy of the matrix that a solver other
  /// than the default keeps.
  void release_factorization()
  {
    m_solver = Solver();
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
    if(m_updatable)
      return;
#endif
    m_factored = false;
  }
  /*!
    sets the order in which the factorisations of `Default_field_solver` and
    `Simplicial_LDLT_field_solver` eliminate the unknowns, instead of AMD's order of each system:
    `order` lists vertex indices (0-based, in the order of `vertices(mesh)`), typically
    `fill_reducing_vertex_order()`'s of the mesh without the vertices that will be constrained,
    which needs only the mesh and those vertices, and so can be computed beside the field's
    construction. A factorisation eliminates its unknowns in the order in which they appear in
    `order` (vertices that are not unknowns are skipped) when `order` lists every unknown, and
    orders them with AMD otherwise (after a change of the constraints that freed a vertex it does
    not list). An empty `order` (the default) always goes back to AMD. Other solvers, the
    multigrid and `Cholmod_updatable_field_solver`'s updatable factor order their systems
    themselves.
    \throws Parameter_error when an index is not that of a vertex.
  */
  void set_elimination_order(std::vector<int> order)
  {
    for(int v : order)
      if(v < 0 || std::size_t(v) >= m_vertices.size())
        throw Parameter_error("Harmonic_field::set_elimination_order(): " + std::to_string(v) +
                              " is not the index of a vertex");
    m_order = std::move(order);
  }
  /// the number of vertices in components without a constraint (at the last `precompute()`).
  std::size_t number_of_unconstrained_vertices() const { return m_number_of_unconstrained; }
  /// the number of unknowns of the factored system.
  std::size_t number_of_unknowns() const { return m_unknowns.size(); }
  /// the constraint form.
  Constraint_form constraint_form() const { return m_form; }
  /// how many times the system was factored.
  std::size_t number_of_factorizations() const { return m_factorizations; }
  /// with `Cholmod_updatable_field_solver`: factors the system now as the changes of the
  /// constrained set will modify it (CHOLMOD's factor), instead of at the first such change (the
  /// first factorisation is `SimplicialLDLT`'s, about a third faster); nothing with another solver.
  void prepare_updates()
  {
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
    if(updatable() && !m_updatable && !m_constrained.empty())
    {
      m_prepare_updates = true;
      precompute();
    }
#endif
  }
  /// `true` when the factor that changes of the constrained set modify in place is built.
  bool updates_prepared() const
  {
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
    return m_updatable != nullptr;
#else
    return false;
#endif
  }
  /// with `Cholmod_updatable_field_solver`: how many vertices became constrained or free in the
  /// factored system without a new factorisation (since the last one); 0 otherwise.
  std::size_t number_of_updates() const { return m_updates_since_factor; }
  /// with `Cholmod_updatable_field_solver`: the system is factored again when more vertices than
  /// this would change.
  static constexpr std::size_t maximum_updates = 2000;

private:
  // -L_fc x_c at the free vertex i: minus the terms of its row at constrained vertices, in
  // increasing order of the constrained vertex (both solves' right-hand sides)
  double minus_constrained_terms(std::size_t i) const
  {
    double sum = 0.;
    for(Eigen::SparseMatrix<double>::InnerIterator it(m_L, int(i)); it; ++it)
    {
      const std::size_t c = std::size_t(it.row());
      if(c != i && m_slot[c] >= 0)
        sum -= it.value() * m_value[c];
    }
    return sum;
  }
  typedef internal::Factoring_solver<SolverTraits> Solver;

  // the rows of the unknowns in the order set by set_elimination_order() (row eliminated k-th at
  // k), or nothing (AMD's order) when none is set or it does not list every unknown
  std::vector<int> elimination_order_of_unknowns() const
  {
    std::vector<int> order;
    if(m_order.size() < m_unknowns.size())
      return order;
    order.reserve(m_unknowns.size());
    std::vector<char> placed(m_unknowns.size(), 0);
    for(int v : m_order)
    {
      const long r = m_row[std::size_t(v)];
      if(r >= 0 && !placed[std::size_t(r)])
      {
        placed[std::size_t(r)] = 1;
        order.push_back(int(r));
      }
    }
    if(order.size() < m_unknowns.size())
      order.clear();
    return order;
  }

  // the Laplacian restricted to the vertices with an index in `row` (-1: left out), size m; the
  // indices increase with the vertices' (0, 1, ... m-1 in vertex order), so that each column's
  // entries stay in order and are copied as they are
  Eigen::SparseMatrix<double> restricted_laplacian(const std::vector<long>& row, std::size_t m) const
  {
    typedef Eigen::SparseMatrix<double>::StorageIndex Index;
    Eigen::SparseMatrix<double> restricted(static_cast<long>(m), static_cast<long>(m));
    std::size_t entries = 0;
    for(int col = 0; col < m_L.outerSize(); ++col)
      if(row[std::size_t(col)] >= 0)
        for(Eigen::SparseMatrix<double>::InnerIterator it(m_L, col); it; ++it)
          if(row[std::size_t(it.row())] >= 0)
            ++entries;
    restricted.resizeNonZeros(Eigen::Index(entries));
    Index* outer = restricted.outerIndexPtr();
    Index* inner = restricted.innerIndexPtr();
    double* value = restricted.valuePtr();
    std::size_t k = 0;
    CGAL_assertion_code(long last = -1;)
    for(int col = 0; col < m_L.outerSize(); ++col)
    {
      const long c = row[std::size_t(col)];
      if(c < 0)
        continue;
      CGAL_assertion(c == last + 1);
      CGAL_assertion_code(last = c;)
      outer[c] = Index(k);
      for(Eigen::SparseMatrix<double>::InnerIterator it(m_L, col); it; ++it)
      {
        const long r = row[std::size_t(it.row())];
        if(r >= 0)
        {
          inner[k] = Index(r);
          value[k++] = it.value();
        }
      }
    }
    outer[m] = Index(k);
    return restricted;
  }

  // whether the factored system is modified in place (CHOLMOD's updates, HARD form)
  bool updatable() const { return internal::Is_updatable_solver<SolverTraits>::value && m_form == Constraint_form::HARD; }

#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  // update() with the updatable factor: the vertices whose constraint came or went since the last
  // solve change the factored system in place, unless a component gains its first constraint or
  // loses its last, or too many change: then the system is factored again
  template <typename VertexFieldMap>
  void update_updatable(VertexFieldMap field)
  {
    const std::size_t n = m_vertices.size();
    if(m_factored && m_set_changed && m_updatable)
    {
      // in increasing vertex order
      std::vector<std::size_t> added, removed;
      std::vector<char> component_has(n, 0);
      bool refactor = false;
      for(std::size_t c : m_constrained)
      {
        component_has[m_component[c]] = 1;
        if(m_active[c] < 0)
          refactor = true; // a component without a constraint at the factorisation
      }
      for(std::size_t a = 0; a < m_active_vertices.size() && !refactor; ++a)
      {
        const std::size_t i = m_active_vertices[a];
        if(!component_has[m_component[i]])
          refactor = true; // a component lost its last constraint
        else if(m_slot[i] >= 0 && !m_updatable->is_constrained(a))
          added.push_back(a);
        else if(m_slot[i] < 0 && m_updatable->is_constrained(a))
          removed.push_back(a);
      }
      refactor = refactor || m_updates_since_factor + added.size() + removed.size() > maximum_updates;
      if(!refactor)
      {
        for(std::size_t a : added)
          m_updatable->constrain(a);
        for(std::size_t a : removed)
          m_updatable->free(a);
        m_updates_since_factor += added.size() + removed.size();
        m_set_changed = false;
      }
    }
    if(!m_factored || m_set_changed || !m_updatable)
      precompute();
    // b: the constraint values at constrained vertices, -L_fc x_c at free ones
    // (each row's terms in increasing order of the constrained vertex)
    std::vector<double> b(m_active_vertices.size(), 0.), x;
    internal::parallel_for_index(
        m_active_vertices.size(), m_parallel,
        [&](std::size_t a) {
          const std::size_t i = m_active_vertices[a];
          b[a] = m_slot[i] >= 0 ? m_value[i] : minus_constrained_terms(i);
        },
        rhs_grain);
    m_updatable->solve(b, x);
    for(std::size_t i = 0; i < n; ++i)
    {
      const double value = m_active[i] >= 0 ? x[std::size_t(m_active[i])] : m_unconstrained_value;
      if(!std::isfinite(value))
        throw Error("Harmonic_field::update(): the solution is not finite (degenerate mesh or weights)");
      put(field, m_vertices[i], value);
    }
  }
#endif

  const TriangleMesh& m_mesh;
  VertexPointMap m_vpm;
  Constraint_form m_form;
  double m_w;
  double m_unconstrained_value;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type m_index;
  std::vector<vertex_descriptor> m_vertices;
  Eigen::SparseMatrix<double> m_L;
  std::vector<std::size_t> m_component;
  // the constraints: each vertex's value and its place in the list of constrained vertices (-1: none)
  std::vector<double> m_value;
  std::vector<long> m_slot;
  std::vector<std::size_t> m_constrained;
  std::vector<long> m_row;
  std::vector<std::size_t> m_unknowns;
  std::vector<int> m_order; // set_elimination_order()'s
  std::size_t m_number_of_unconstrained = 0;
  typename Solver::Matrix m_A;
  Solver m_solver;
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  std::unique_ptr<internal::Updatable_factor> m_updatable;
  std::vector<long> m_active;                              // vertex -> its row there, -1 when none
  std::vector<std::size_t> m_active_vertices;
#endif
  std::size_t m_updates_since_factor = 0;
  bool m_prepare_updates = false;
  bool m_parallel = false;
  static constexpr std::size_t rhs_grain = 4096; // rows per task of the right-hand side
  bool m_set_changed = true;
  bool m_factored = false;
  std::size_t m_factorizations = 0;
};

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief a fill-reducing elimination order of the vertices of `mesh`: Eigen's approximate minimum
  degree (AMD) order of the graph of its edges, without the vertices of `left_out` (a range of
  vertex descriptors: typically those that stay constrained), as vertex indices in the order of
  `vertices(mesh)`.

  For `Harmonic_field::set_elimination_order()`, with the vertices that will be constrained left
  out: it is then the order that the factorisation would compute (the same bits), but it needs
  only the mesh and those vertices, so it can run while the field's Laplacian is assembled
  (AMD is a third of the first factorisation's time on a 100k-face scan's system).
*/
template <typename TriangleMesh, typename VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> >
std::vector<int> fill_reducing_vertex_order(const TriangleMesh& mesh, const VertexRange& left_out = VertexRange())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  auto index = get(CGAL::dynamic_vertex_property_t<int>(), mesh);
  int n = 0;
  for(vertex_descriptor v : vertices(mesh))
    put(index, v, n++);
  // each vertex's place in the graph (-1: left out)
  std::vector<int> node(std::size_t(n), 0);
  for(vertex_descriptor v : left_out)
    node[std::size_t(get(index, v))] = -1;
  std::vector<int> vertex;
  for(int i = 0; i < n; ++i)
    if(node[std::size_t(i)] >= 0)
    {
      node[std::size_t(i)] = int(vertex.size());
      vertex.push_back(i);
    }
  const int m = int(vertex.size());
  // the graph's lower triangle and diagonal, as a pattern, column by column (each node and its
  // neighbours after it, in order)
  Eigen::SparseMatrix<double> g(m, m);
  {
    std::vector<int> outer(std::size_t(m) + 1, 0), inner;
    inner.reserve(std::size_t(m) + std::size_t(num_edges(mesh)));
    // (the nodes are numbered in the order of vertices(mesh))
    for(vertex_descriptor v : vertices(mesh))
    {
      const int k = node[std::size_t(get(index, v))];
      if(k < 0)
        continue;
      outer[std::size_t(k)] = int(inner.size());
      inner.push_back(k);
      const std::size_t first = inner.size();
      const auto around = halfedge(v, mesh);
      if(around == boost::graph_traits<TriangleMesh>::null_halfedge())
        continue; // an isolated vertex
      for(auto h : halfedges_around_target(around, mesh))
      {
        const int a = node[std::size_t(get(index, source(h, mesh)))];
        if(a > k)
          inner.push_back(a);
      }
      std::sort(inner.begin() + std::ptrdiff_t(first), inner.end());
      inner.erase(std::unique(inner.begin() + std::ptrdiff_t(first), inner.end()), inner.end());
    }
    outer[std::size_t(m)] = int(inner.size());
    g.resizeNonZeros(Eigen::Index(inner.size()));
    std::copy(outer.begin(), outer.end(), g.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), g.innerIndexPtr());
    std::fill(g.valuePtr(), g.valuePtr() + inner.size(), 1.);
  }
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
  Eigen::AMDOrdering<int> amd;
  amd(g.selfadjointView<Eigen::Lower>(), p);
  std::vector<int> order(static_cast<std::size_t>(m));
  for(int k = 0; k < m; ++k)
    order[std::size_t(k)] = vertex[std::size_t(p.indices()[k])];
  return order;
}

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief computes the harmonic field with the constraints `constraints` (a range of
  `std::pair<vertex_descriptor, double>`) and writes it into `field`, in one call.

  Named parameters as for the constructor of `Harmonic_field`; the weights are
  `Concavity_aware_cotangent_weights<>` with their defaults.
*/
template <typename TriangleMesh, typename ConstraintRange, typename VertexFieldMap,
          typename NamedParameters = parameters::Default_named_parameters>
void compute_harmonic_field(const TriangleMesh& mesh, const ConstraintRange& constraints, VertexFieldMap field,
                            const NamedParameters& np = parameters::default_values())
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  Harmonic_field<TriangleMesh, Concavity_aware_cotangent_weights<>, internal::Default_field_solver, VPM> h(
      mesh, Concavity_aware_cotangent_weights<>(), np);
  for(const auto& c : constraints)
    h.add_constraint(c.first, c.second);
  h.update(field);
}

/*!
  \ingroup PkgDentalSegmentationHarmonicField
  \brief the gradient of a piecewise-linear vertex field on each face: writes a `Vector_3` of the
  point's kernel into `gradients` (a writable face property map); 0 on a zero-area face.
*/
template <typename TriangleMesh, typename VertexFieldMap, typename FaceGradientMap>
void compute_face_gradients(const TriangleMesh& mesh, const VertexFieldMap& field, FaceGradientMap gradients)
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Vector_3 Vector;
  const VPM vpm = get(CGAL::vertex_point, mesh);
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    const auto a = source(h, mesh), b = target(h, mesh), c = target(next(h, mesh), mesh);
    const Vector n = CGAL::cross_product(get(vpm, b) - get(vpm, a), get(vpm, c) - get(vpm, a));
    const double n2 = CGAL::to_double(n.squared_length());
    if(!(n2 > 0.))
    {
      put(gradients, f, Vector(0, 0, 0));
      continue;
    }
    // grad = sum_i f_i (n x e_i) / |n|^2, e_i the edge opposite vertex i, counter-clockwise
    const Vector g = get(field, a) * CGAL::cross_product(n, get(vpm, c) - get(vpm, b)) +
                     get(field, b) * CGAL::cross_product(n, get(vpm, a) - get(vpm, c)) +
                     get(field, c) * CGAL::cross_product(n, get(vpm, b) - get(vpm, a));
    put(gradients, f, g / n2);
  }
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_HARMONIC_FIELD_H
