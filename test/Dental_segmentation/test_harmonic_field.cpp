// The harmonic field: linear reproduction, maximum principle, the three constraint forms,
// precompute / update, unconstrained components, degenerate faces, and the concavity factor.
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/Cotangent_weights.h>
#include <CGAL/Dental_segmentation/Uniform_weights.h>
#include <CGAL/Dental_segmentation/Minimum_curvature_concavity.h>

#include "test_helpers.h"

#include <CGAL/boost/graph/helpers.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;

namespace {

// a strip of equilateral triangles, rows x columns, x in [0, length]
Mesh equilateral_strip(int rows, int columns, double offset_y = 0.)
{
  Mesh m;
  std::vector<std::vector<Vertex> > v(rows + 1);
  for(int r = 0; r <= rows; ++r)
    for(int c = 0; c <= columns; ++c)
      v[r].push_back(m.add_vertex(CGAL::Epick::Point_3(c + 0.5 * (r % 2), offset_y + r * std::sqrt(3.) / 2., 0)));
  for(int r = 0; r < rows; ++r)
    for(int c = 0; c < columns; ++c)
      if(r % 2 == 0)
      {
        m.add_face(v[r][c], v[r][c + 1], v[r + 1][c]);
        if(c + 1 <= columns)
          m.add_face(v[r][c + 1], v[r + 1][c + 1], v[r + 1][c]);
      }
      else
      {
        m.add_face(v[r][c], v[r + 1][c + 1], v[r + 1][c]);
        m.add_face(v[r][c], v[r][c + 1], v[r + 1][c + 1]);
      }
  return m;
}

// constrains the first and last vertex of each row to x / length
template <typename Field>
void constrain_ends(const Mesh& m, Field& h, double length)
{
  double xmin = 1e9, xmax = -1e9;
  for(Vertex v : vertices(m))
  {
    xmin = std::min(xmin, m.point(v).x());
    xmax = std::max(xmax, m.point(v).x());
  }
  for(Vertex v : vertices(m))
    if(m.point(v).x() < xmin + 0.6 || m.point(v).x() > xmax - 0.6)
      h.add_constraint(v, m.point(v).x() / length);
}

template <typename Weights>
double max_linear_error(const Mesh& m, DS::Constraint_form form, double w = 1000.)
{
  DS::Harmonic_field<Mesh, Weights> h(m, Weights(),
                                      DS::parameters::constraint_form(form, DS::parameters::constraint_weight(w)));
  const double length = 20.5;
  constrain_ends(m, h, length);
  auto field = get(CGAL::dynamic_vertex_property_t<double>(), m);
  h.update(field);
  double e = 0;
  for(Vertex v : vertices(m))
    e = std::max(e, std::abs(get(field, v) - m.point(v).x() / length));
  return e;
}

std::pair<double, double> range(const Mesh& m, const std::vector<double>& f)
{
  (void)m;
  return {*std::min_element(f.begin(), f.end()), *std::max_element(f.begin(), f.end())};
}

} // namespace

TEST(HarmonicField, ReproducesLinearFunctionsOnAStrip)
{
  const Mesh m = equilateral_strip(6, 20);
  EXPECT_LT(max_linear_error<DS::Uniform_weights>(m, DS::Constraint_form::HARD), 1e-9);
  EXPECT_LT(max_linear_error<DS::Cotangent_weights>(m, DS::Constraint_form::HARD), 1e-9);
  EXPECT_LT(max_linear_error<DS::Cotangent_weights>(m, DS::Constraint_form::PENALTY), 1e-4);
  // the paper's soft least squares also minimises |Lx|^2 on the constrained rows, where a linear
  // function has a non-zero Laplacian (the strip's ends): it does not give the harmonic field
  const double soft = max_linear_error<DS::Cotangent_weights>(m, DS::Constraint_form::SOFT_LEAST_SQUARES);
  EXPECT_GT(soft, 1e-2);
  EXPECT_LT(soft, 0.1);
}

TEST(HarmonicField, FaceGradientOfALinearField)
{
  const Mesh m = equilateral_strip(4, 10);
  auto field = get(CGAL::dynamic_vertex_property_t<double>(), m);
  for(Vertex v : vertices(m))
    put(field, v, 2. * m.point(v).x() - 3. * m.point(v).y());
  auto grad = get(CGAL::dynamic_face_property_t<CGAL::Epick::Vector_3>(), m);
  DS::compute_face_gradients(m, field, grad);
  for(auto f : faces(m))
  {
    EXPECT_NEAR(get(grad, f).x(), 2., 1e-9);
    EXPECT_NEAR(get(grad, f).y(), -3., 1e-9);
    EXPECT_NEAR(get(grad, f).z(), 0., 1e-9);
  }
}

TEST(HarmonicField, PenaltyConvergesToHardAndUpdateReusesTheFactorisation)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  auto constrain = [&](auto& h, double top) {
    for(Vertex v : vertices(m))
    {
      if(is_border(v, m))
        h.add_constraint(v, 0.5);
      else if(m.point(v).z() > 15.5)
        h.add_constraint(v, m.point(v).x() < 0 ? top : 1. - top);
    }
  };
  auto solve = [&](DS::Constraint_form form, double w, double top) {
    DS::Harmonic_field<Mesh> h(m, DS::Concavity_aware_cotangent_weights<>(),
                               DS::parameters::constraint_form(form, DS::parameters::constraint_weight(w)));
    constrain(h, top);
    std::vector<double> f(m.number_of_vertices());
    h.update(CGAL::make_property_map(f));
    return f;
  };
  const auto hard = solve(DS::Constraint_form::HARD, 1., 1.);
  auto diff = [&](const std::vector<double>& a) {
    double d = 0;
    for(std::size_t i = 0; i < a.size(); ++i)
      d = std::max(d, std::abs(a[i] - hard[i]));
    return d;
  };
  const double d100 = diff(solve(DS::Constraint_form::PENALTY, 100., 1.));
  const double d10000 = diff(solve(DS::Constraint_form::PENALTY, 10000., 1.));
  EXPECT_LT(d10000, d100);
  EXPECT_LT(d10000, 1e-3);
  // the maximum principle: hard and penalty stay inside the constraint range
  const auto r = range(m, hard);
  EXPECT_GE(r.first, -1e-9);
  EXPECT_LE(r.second, 1. + 1e-9);

  // update after changing values only: no new factorisation, same as a fresh solve
  DS::Harmonic_field<Mesh> h(m);
  constrain(h, 1.);
  std::vector<double> f(m.number_of_vertices());
  h.update(CGAL::make_property_map(f));
  EXPECT_EQ(h.number_of_factorizations(), 1u);
  constrain(h, 0.); // same vertices, other values
  h.update(CGAL::make_property_map(f));
  EXPECT_EQ(h.number_of_factorizations(), 1u);
  const auto fresh = solve(DS::Constraint_form::HARD, 1., 0.);
  for(std::size_t i = 0; i < f.size(); ++i)
    ASSERT_NEAR(f[i], fresh[i], 1e-10);
  // changing the set re-factors
  Vertex border_vertex = *vertices(m).begin();
  for(Vertex v : vertices(m))
    if(is_border(v, m))
    {
      border_vertex = v;
      break;
    }
  h.remove_constraint(border_vertex);
  h.update(CGAL::make_property_map(f));
  EXPECT_EQ(h.number_of_factorizations(), 2u);
}

TEST(HarmonicField, SoftLeastSquaresMeetsItsConstraintsAsTheWeightGrows)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  auto residual = [&](double w) {
    DS::Harmonic_field<Mesh> h(m, DS::Concavity_aware_cotangent_weights<>(),
                               DS::parameters::constraint_form(DS::Constraint_form::SOFT_LEAST_SQUARES,
                                                               DS::parameters::constraint_weight(w)));
    std::vector<std::pair<Vertex, double> > c;
    for(Vertex v : vertices(m))
      if(is_border(v, m))
        c.emplace_back(v, 0.);
      else if(m.point(v).z() > 15.5)
        c.emplace_back(v, 1.);
    for(const auto& vc : c)
      h.add_constraint(vc.first, vc.second);
    std::vector<double> f(m.number_of_vertices());
    h.update(CGAL::make_property_map(f));
    double r = 0;
    for(const auto& vc : c)
      r = std::max(r, std::abs(f[vc.first] - vc.second));
    return r;
  };
  const double r10 = residual(10.), r1000 = residual(1000.);
  EXPECT_LT(r1000, r10);
  EXPECT_LT(r1000, 1e-3);
}

TEST(HarmonicField, UnconstrainedComponentGetsTheStatedValue)
{
  Mesh m = equilateral_strip(2, 6);
  const Mesh other = equilateral_strip(2, 6, 100.);
  CGAL::copy_face_graph(other, m);
  DS::Harmonic_field<Mesh, DS::Cotangent_weights> h(m, DS::Cotangent_weights(),
                                                    DS::parameters::unconstrained_value(-1.));
  Vertex first = *vertices(m).begin(), last = first;
  for(Vertex v : vertices(m))
    if(m.point(v).y() < 50. && m.point(v).x() > m.point(last).x())
      last = v;
  h.add_constraint(first, 0.);
  h.add_constraint(last, 1.);
  std::vector<double> f(m.number_of_vertices());
  ASSERT_NO_THROW(h.update(CGAL::make_property_map(f)));
  EXPECT_EQ(h.number_of_unconstrained_vertices(), other.number_of_vertices());
  for(Vertex v : vertices(m))
  {
    if(m.point(v).y() > 50.)
    {
      EXPECT_EQ(f[v], -1.);
    }
    else
    {
      EXPECT_GE(f[v], 0.);
      EXPECT_LE(f[v], 1.);
    }
  }
}

TEST(HarmonicField, ErrorsAndDegenerateFaces)
{
  Mesh m = equilateral_strip(2, 6);
  DS::Harmonic_field<Mesh> none(m);
  std::vector<double> f(m.number_of_vertices());
  EXPECT_THROW(none.update(CGAL::make_property_map(f)), DS::Error);
  EXPECT_THROW(none.add_constraint(*vertices(m).begin(), std::numeric_limits<double>::quiet_NaN()),
               DS::Parameter_error);
  EXPECT_THROW(none.add_constraint(*vertices(m).begin(), 1.5), DS::Parameter_error);
  EXPECT_THROW(DS::Cotangent_weights(-1.), DS::Parameter_error);
  EXPECT_THROW(DS::Concavity_aware_cotangent_weights<>(0.), DS::Parameter_error);
  // zero-area faces: a vertex moved onto its neighbour
  Vertex a = Vertex(1), b = Vertex(2);
  m.point(a) = m.point(b);
  DS::Harmonic_field<Mesh, DS::Cotangent_weights> h(m);
  h.add_constraint(Vertex(0), 0.);
  h.add_constraint(Vertex(6), 1.);
  ASSERT_NO_THROW(h.update(CGAL::make_property_map(f)));
  for(double x : f)
  {
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GE(x, -1e-9);
    EXPECT_LE(x, 1. + 1e-9);
  }
}

TEST(HarmonicField, ConcavityFactorPutsTheHalfLevelOnTheCrease)
{
  // one tooth's feature points at 1, the scan's boundary (a gum ring) at 0: the region above 0.5
  // should be that tooth
  const auto& jaw = test_helpers::small_jaw();
  const Mesh& m = jaw.mesh;
  const auto& tooth = jaw.teeth[5]; // 42
  auto iou = [&](const auto& weights) {
    DS::Harmonic_field<Mesh, std::decay_t<decltype(weights)> > h(m, weights);
    for(Vertex v : vertices(m))
    {
      if(is_border(v, m))
        h.add_constraint(v, 0.);
      for(const auto& p : tooth.feature_points)
        if(CGAL::squared_distance(m.point(v), p) < 1.0)
          h.add_constraint(v, 1.);
    }
    std::vector<double> f(m.number_of_vertices());
    h.update(CGAL::make_property_map(f));
    double inter = 0, uni = 0;
    for(auto fd : faces(m))
    {
      double mean = 0;
      for(Vertex v : CGAL::vertices_around_face(halfedge(fd, m), m))
        mean += f[v] / 3.;
      const bool pred = mean > 0.5, truth = jaw.face_labels[fd] == tooth.label;
      const double area = CGAL::Polygon_mesh_processing::face_area(fd, m);
      inter += (pred && truth) ? area : 0.;
      uni += (pred || truth) ? area : 0.;
    }
    return inter / uni;
  };
  const double plain = iou(DS::Cotangent_weights());
  const double concave = iou(DS::Concavity_aware_cotangent_weights<>());
  // minimum curvature from a 2-ring jet fit: on this coarse mesh (1.15 mm edges) the fit smooths
  // the crease; measured IoU 0.51 at threshold 0.3, 0.74 at 0.6, 0.71 (= plain) from 1.0 up
  const double curvature =
      iou(DS::Concavity_aware_cotangent_weights<DS::Minimum_curvature_concavity>(0.01, DS::Minimum_curvature_concavity()));
  std::cout << "IoU of the 0.5 region with the tooth: cotangent " << plain << ", concavity-aware (normals) "
            << concave << ", concavity-aware (minimum curvature) " << curvature << std::endl;
  EXPECT_GT(concave, plain + 0.2);
  EXPECT_GT(concave, 0.6);
  EXPECT_GT(curvature, plain + 0.01);
}

namespace {
// the small jaw's border at 0.5 and its crowns' tops at 1 (x < 0) or 0
template <typename Field>
void constrain_crowns(Field& h, const Mesh& m)
{
  for(Vertex v : vertices(m))
    if(is_border(v, m))
      h.add_constraint(v, 0.5);
    else if(m.point(v).z() > 15.5)
      h.add_constraint(v, m.point(v).x() < 0 ? 1. : 0.);
}

// the small jaw's field with the constraints above, solved with `Solver`
template <typename Solver>
std::vector<double> crown_field(const Mesh& m)
{
  DS::Harmonic_field<Mesh, DS::Concavity_aware_cotangent_weights<>, Solver> h(m);
  constrain_crowns(h, m);
  std::vector<double> f(m.number_of_vertices());
  h.update(CGAL::make_property_map(f));
  return f;
}
} // namespace

TEST(HarmonicField, CholmodAgreesWithSimplicialLDLT)
{
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  const Mesh& m = test_helpers::small_jaw().mesh;
  const auto a = crown_field<DS::Simplicial_LDLT_field_solver>(m);
  const auto b = crown_field<DS::Cholmod_field_solver>(m);
  for(std::size_t i = 0; i < a.size(); ++i)
    ASSERT_NEAR(a[i], b[i], 1e-8);
#else
  GTEST_SKIP() << "built without CHOLMOD (DENTAL_SEGMENTATION_WITH_CHOLMOD=OFF or libsuitesparse-dev missing)";
#endif
}

// the default solver frees the matrix before the factor is made, with Eigen's own ordering: the
// field is Eigen's SimplicialLDLT's to the last bit; a released factorisation is made again by
// the next update(), the same field again (with each solver, the updatable one included)
TEST(HarmonicField, ReleasedFactorizationSolvesTheSame)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  auto field = [&](auto solver_tag, bool release) {
    typedef decltype(solver_tag) Solver;
    DS::Harmonic_field<Mesh, DS::Concavity_aware_cotangent_weights<>, Solver> h(m);
    constrain_crowns(h, m);
    std::vector<double> f(m.number_of_vertices());
    h.update(CGAL::make_property_map(f));
    if(release)
    {
      h.release_factorization();
      std::vector<double> again(m.number_of_vertices(), -1.);
      h.update(CGAL::make_property_map(again));
      EXPECT_EQ(h.number_of_factorizations(), 2u);
      EXPECT_EQ(again, f) << "solved again after release_factorization()";
    }
    else
      EXPECT_EQ(h.number_of_factorizations(), 1u);
    return f;
  };
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Eigen_LDLT;
  const auto eigen = field(Eigen_LDLT(), false);
  EXPECT_EQ(field(DS::Simplicial_LDLT_field_solver(), false), eigen);
  EXPECT_EQ(field(DS::Simplicial_LDLT_field_solver(), true), eigen);
  field(Eigen_LDLT(), true);
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  // the updatable solver's first factor is SimplicialLDLT's; released, the next update() builds
  // CHOLMOD's instead (a field equal up to rounding)
  DS::Harmonic_field<Mesh, DS::Concavity_aware_cotangent_weights<>, DS::Cholmod_updatable_field_solver> h(m);
  constrain_crowns(h, m);
  std::vector<double> f(m.number_of_vertices()), g(m.number_of_vertices());
  h.update(CGAL::make_property_map(f));
  EXPECT_EQ(f, eigen);
  EXPECT_FALSE(h.updates_prepared());
  h.release_factorization();
  h.update(CGAL::make_property_map(g));
  EXPECT_TRUE(h.updates_prepared());
  for(std::size_t i = 0; i < f.size(); ++i)
    ASSERT_NEAR(f[i], g[i], 1e-9);
#endif
}

// an elimination order given beforehand: fill_reducing_vertex_order() of the mesh without the
// constrained vertices is the order the factorisation computes (the same field to the last bit);
// any other order that lists every unknown is used (the natural one: the same field up to
// rounding, and the factor eliminates in that order); one that misses an unknown, or none, leaves
// the factorisation to AMD; an index that is no vertex's is refused
TEST(HarmonicField, EliminationOrderGivenBeforehand)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  const auto amd = crown_field<DS::Simplicial_LDLT_field_solver>(m);
  std::vector<Vertex> constrained;
  {
    DS::Harmonic_field<Mesh> probe(m);
    constrain_crowns(probe, m);
    for(Vertex v : vertices(m))
      if(is_border(v, m) || m.point(v).z() > 15.5)
        constrained.push_back(v);
  }
  ASSERT_GT(constrained.size(), 10u);
  const std::vector<int> order = DS::fill_reducing_vertex_order(m, constrained);
  EXPECT_EQ(order.size(), m.number_of_vertices() - constrained.size());
  auto field_with = [&](const std::vector<int>& o) {
    DS::Harmonic_field<Mesh> h(m);
    h.set_elimination_order(o);
    constrain_crowns(h, m);
    std::vector<double> f(m.number_of_vertices());
    h.update(CGAL::make_property_map(f));
    return f;
  };
  EXPECT_EQ(field_with(order), amd);
  std::vector<int> natural;
  for(Vertex v : vertices(m))
    natural.push_back(int(std::size_t(v)));
  const auto f = field_with(natural);
  for(std::size_t i = 0; i < f.size(); ++i)
    ASSERT_NEAR(f[i], amd[i], 1e-9);
  std::vector<int> missing(order.begin() + 1, order.end());
  EXPECT_EQ(field_with(missing), amd);
  EXPECT_EQ(field_with(std::vector<int>()), amd);
  DS::Harmonic_field<Mesh> h(m);
  EXPECT_THROW(h.set_elimination_order({0, int(m.number_of_vertices())}), DS::Parameter_error);
  EXPECT_THROW(h.set_elimination_order({-1}), DS::Parameter_error);

  // the solver's factor eliminates in the order it is given, and without one as Eigen's
  // SimplicialLDLT does (its permutation and factor, bit for bit)
  Eigen::SparseMatrix<double> A(4, 4);
  std::vector<Eigen::Triplet<double> > t = {{0, 0, 4.}, {1, 1, 5.}, {2, 2, 6.}, {3, 3, 7.}, {1, 0, -1.}, {0, 1, -1.},
                                            {3, 1, -2.}, {1, 3, -2.}, {3, 2, -1.}, {2, 3, -1.}};
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > eigen(A);
  DS::internal::Simplicial_LDLT_freeing own;
  Eigen::SparseMatrix<double> a = A;
  own.compute_and_free(a);
  EXPECT_EQ(a.nonZeros(), 0);
  EXPECT_TRUE(own.permutationPinv().indices() == eigen.permutationPinv().indices());
  const Eigen::SparseMatrix<double> own_l = own.matrixL().nestedExpression(), eigen_l = eigen.matrixL().nestedExpression();
  EXPECT_TRUE(Eigen::MatrixXd(own_l) == Eigen::MatrixXd(eigen_l));
  EXPECT_TRUE(own.vectorD() == eigen.vectorD());
#if !EIGEN_VERSION_AT_LEAST(3, 4, 90) // (a later Eigen: AMD's order always, see Harmonic_field.h)
  const std::vector<int> given = {2, 0, 3, 1};
  a = A;
  own.compute_and_free(a, given);
  ASSERT_EQ(own.info(), Eigen::Success);
  for(int k = 0; k < 4; ++k)
    EXPECT_EQ(own.permutationPinv().indices()[k], given[std::size_t(k)]);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(4, 1., 4.);
  EXPECT_LT((A * own.solve(b) - b).norm(), 1e-12);
#endif
}

// the multigrid solver of the largest systems (internal/aggregation_multigrid.h), on the small
// jaw's hard-constrained system with the default weights (whose concave edges weigh a hundredth
// of the others) and a hierarchy of several levels: the direct factor's solution to a relative
// residual of 1e-8, in a few tens of iterations, the same bits at every solve
TEST(HarmonicField, MultigridSolvesAsTheDirectFactor)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  const std::vector<double> w = DS::Concavity_aware_cotangent_weights<>().edge_weights(m, get(CGAL::vertex_point, m));
  // the constraints as constrain_crowns() sets them
  std::vector<double> value(m.number_of_vertices(), std::numeric_limits<double>::quiet_NaN());
  for(Vertex v : vertices(m))
    if(is_border(v, m))
      value[v] = 0.5;
    else if(m.point(v).z() > 15.5)
      value[v] = m.point(v).x() < 0 ? 1. : 0.;
  std::vector<int> row(m.number_of_vertices(), -1);
  int n = 0;
  for(Vertex v : vertices(m))
    if(std::isnan(value[v]) && m.is_isolated(v) == false)
      row[v] = n++;
  std::vector<Eigen::Triplet<double> > t;
  std::vector<double> diagonal(m.number_of_vertices(), 0.);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  std::size_t k = 0;
  for(auto e : edges(m))
  {
    const Vertex i = source(halfedge(e, m), m), j = target(halfedge(e, m), m);
    const double wij = w[k++];
    diagonal[i] += wij;
    diagonal[j] += wij;
    for(auto [a, c] : {std::make_pair(i, j), std::make_pair(j, i)})
      if(row[a] >= 0)
      {
        if(row[c] >= 0)
          t.emplace_back(row[a], row[c], -wij);
        else
          b[row[a]] += wij * value[c];
      }
  }
  for(Vertex v : vertices(m))
    if(row[v] >= 0)
      t.emplace_back(row[v], row[v], diagonal[v]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd direct = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >(A).solve(b);
  DS::internal::Aggregation_multigrid mg(300);
  ASSERT_TRUE(mg.compute(A));
  EXPECT_GE(mg.level_sizes().size(), 3u) << "a hierarchy of several levels";
  Eigen::VectorXd x, again;
  ASSERT_TRUE(mg.solve(b, x));
  EXPECT_LT(mg.iterations(), 60);
  EXPECT_LE((A * x - b).norm(), 1e-8 * b.norm());
  EXPECT_LT((x - direct).lpNorm<Eigen::Infinity>(), 1e-6);
  ASSERT_TRUE(mg.solve(b, again));
  EXPECT_TRUE(x == again);
  // not positive definite: said, not solved
  Eigen::SparseMatrix<double> negative = -A;
  EXPECT_FALSE(DS::internal::Aggregation_multigrid(300).compute(negative));
}

// Harmonic_field with the solver that iterates from the first unknown on: the direct solver's
// field within the iterations' tolerance, with every constraint met exactly
TEST(HarmonicField, MultigridFieldSolverGivesTheDirectField)
{
  const Mesh& m = test_helpers::small_jaw().mesh;
  const auto a = crown_field<DS::Simplicial_LDLT_field_solver>(m);
  const auto b = crown_field<DS::internal::Field_solver<1> >(m);
  double worst = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    worst = (std::max)(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 1e-6);
  for(Vertex v : vertices(m))
  {
    if(is_border(v, m))
    {
      EXPECT_EQ(b[v], 0.5);
    }
  }
}

// when the multigrid's conjugate gradients fail (here they break down on an indefinite matrix,
// whose diagonal is positive and whose coarsest level factors), the solver factors the matrix
// after all, and solves with the factor
TEST(HarmonicField, MultigridFallsBackToTheFactor)
{
  Eigen::SparseMatrix<double> A(2, 2);
  std::vector<Eigen::Triplet<double> > t = {{0, 0, 1.}, {1, 1, 1.}, {0, 1, 2.}, {1, 0, 2.}}; // eigenvalues 3 and -1
  A.setFromTriplets(t.begin(), t.end());
  DS::internal::Aggregation_multigrid direct;
  ASSERT_TRUE(direct.compute(A));
  Eigen::VectorXd b(2), x;
  b << 1., 0.;
  EXPECT_FALSE(direct.solve(b, x)) << "the conjugate gradients do not solve an indefinite system";
  DS::internal::Field_solver<1> solver; // (the multigrid from one unknown on)
  const CGAL::Eigen_sparse_matrix<double> M(A);
  CGAL::Eigen_vector<double> B(2), X(2);
  B[0] = 1.;
  B[1] = 0.;
  double D = 0;
  ASSERT_TRUE(solver.factor(M, D));
  ASSERT_TRUE(solver.linear_solver(B, X));
  EXPECT_NEAR(X[0], -1. / 3., 1e-12);
  EXPECT_NEAR(X[1], 2. / 3., 1e-12);
}

TEST(HarmonicField, RejectsNonFiniteCoordinates)
{
  Mesh m = equilateral_strip(2, 4);
  m.point(Vertex(3)) = CGAL::Epick::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(DS::Harmonic_field<Mesh>{m}, DS::Parameter_error);
}

TEST(HarmonicField, MinimumCurvatureSign)
{
  // a convex bump (crown) has positive minimum curvature at its top; the neck crease negative
  const auto& jaw = test_helpers::small_jaw();
  const Mesh& m = jaw.mesh;
  const auto k = DS::Minimum_curvature_concavity().minimum_curvatures(m, m.points());
  double crease = 0, crown = 0;
  std::size_t nc = 0, nt = 0;
  for(Vertex v : vertices(m))
  {
    std::set<int> labels;
    for(auto f : CGAL::faces_around_target(halfedge(v, m), m))
      if(f != Mesh::null_face())
        labels.insert(jaw.face_labels[f]);
    if(labels.size() == 2 && labels.count(0))
    {
      crease += k[v];
      ++nc;
    }
  }
  for(const auto& t : jaw.teeth)
  {
    Vertex best = *vertices(m).begin();
    for(Vertex v : vertices(m))
      if(CGAL::squared_distance(m.point(v), t.crown_tip) < CGAL::squared_distance(m.point(best), t.crown_tip))
        best = v;
    crown += k[best];
    ++nt;
  }
  EXPECT_LT(crease / nc, -0.3) << "mean minimum curvature on the tooth-gum boundary";
  EXPECT_GT(crown / nt, -0.3) << "mean minimum curvature at the crown tips";
}

TEST(HarmonicField, ConcavityParametersAsNamedParameters)
{
  const auto w = DS::make_concavity_aware_cotangent_weights(
      DS::parameters::concavity_threshold(0.2, DS::parameters::concavity_factor(0.05)));
  EXPECT_DOUBLE_EQ(w.concavity_factor(), 0.05);
  EXPECT_DOUBLE_EQ(w.concavity_test().threshold(), 0.2);
  const auto d = DS::make_concavity_aware_cotangent_weights();
  EXPECT_DOUBLE_EQ(d.concavity_factor(), 0.01);
  EXPECT_DOUBLE_EQ(d.concavity_test().threshold(), 0.1);
}

TEST(HarmonicField, ConcavityAwareWeightsAreTheSameOnTwoThreads)
{
  // set_parallel(): the cotangents and the concavity test at the same time (segment_teeth()'s
  // default unless sequential); every weight the same number, for both concavity tests
  const Mesh& m = test_helpers::small_jaw().mesh;
  auto check = [&](auto weights) {
    EXPECT_FALSE(weights.parallel());
    const std::vector<double> one = weights.edge_weights(m, get(CGAL::vertex_point, m));
    weights.set_parallel(true);
    EXPECT_TRUE(weights.parallel());
    const std::vector<double> two = weights.edge_weights(m, get(CGAL::vertex_point, m));
    ASSERT_EQ(one.size(), num_edges(m));
    EXPECT_EQ(one, two);
    // the concave edges have the small factor: some edges of a jaw are concave, most are not
    const std::vector<double> plain = DS::Cotangent_weights().edge_weights(m, get(CGAL::vertex_point, m));
    std::size_t concave = 0;
    for(std::size_t k = 0; k < plain.size(); ++k)
      concave += two[k] < plain[k];
    EXPECT_GT(concave, 0u);
    EXPECT_LT(concave, plain.size() / 2);
  };
  check(DS::Concavity_aware_cotangent_weights<>());
  check(DS::Concavity_aware_cotangent_weights<DS::Minimum_curvature_concavity>());
}

TEST(HarmonicField, ParallelRightHandSideGivesTheSameField)
{
  // set_parallel(): the system's right-hand side assembled on several threads, row by row in
  // the same order: the same field, number for number, for the hard and the penalty form
  const auto& jaw = test_helpers::small_jaw();
  const Mesh& m = jaw.mesh;
  for(DS::Constraint_form form : {DS::Constraint_form::HARD, DS::Constraint_form::PENALTY})
  {
    auto solve = [&](bool parallel) {
      DS::Harmonic_field<Mesh> h(m, DS::Concavity_aware_cotangent_weights<>(), DS::parameters::constraint_form(form));
      EXPECT_FALSE(h.parallel());
      h.set_parallel(parallel);
      EXPECT_EQ(h.parallel(), parallel);
      for(Vertex v : vertices(m))
      {
        if(is_border(v, m))
          h.add_constraint(v, 0.5);
        for(std::size_t t = 0; t < jaw.teeth.size(); t += 2)
          for(const auto& p : jaw.teeth[t].feature_points)
            if(CGAL::squared_distance(m.point(v), p) < 1.0)
              h.add_constraint(v, t % 4 == 0 ? 1. : 0.);
      }
      std::vector<double> f(m.number_of_vertices());
      h.update(CGAL::make_property_map(f));
      return f;
    };
    const std::vector<double> one = solve(false);
    EXPECT_EQ(solve(true), one);
    const auto r = std::minmax_element(one.begin(), one.end());
    EXPECT_LT(*r.first, 0.2);
    EXPECT_GT(*r.second, 0.8);
  }
}
