// The evaluation metrics, on labellings with known answers.
#include <CGAL/Dental_segmentation/evaluation.h>

#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace DS = CGAL::Dental_segmentation;

namespace {
const DS::IO::Triangle_soup& jaw_soup()
{
  static const DS::IO::Triangle_soup s = DS::IO::triangle_soup_of_mesh(test_helpers::small_jaw().mesh);
  return s;
}
const std::vector<int>& truth() { return test_helpers::small_jaw().face_labels; }
} // namespace

TEST(Evaluation, HungarianMatchesBruteForce)
{
  const std::vector<std::vector<double> > cost = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  const auto m = DS::internal::hungarian_assignment(cost);
  double total = 0;
  for(std::size_t i = 0; i < m.size(); ++i)
    total += cost[i][m[i]];
  std::vector<int> p = {0, 1, 2};
  double best = 1e9;
  do
    best = std::min(best, cost[0][p[0]] + cost[1][p[1]] + cost[2][p[2]]);
  while(std::next_permutation(p.begin(), p.end()));
  EXPECT_DOUBLE_EQ(total, best);
  // rectangular: more columns than rows, and more rows than columns
  const auto r = DS::internal::hungarian_assignment({{5, 1, 9, 9}});
  EXPECT_EQ(r, std::vector<int>{1});
  const auto c = DS::internal::hungarian_assignment({{5}, {1}});
  EXPECT_EQ(c, (std::vector<int>{-1, 0}));
}

TEST(Evaluation, AgainstItself)
{
  const auto s = DS::evaluate_segmentation(jaw_soup(), truth(), truth());
  EXPECT_EQ(s.ground_truth_teeth, 14u);
  EXPECT_EQ(s.found, 14u);
  EXPECT_EQ(s.missed, 0u);
  EXPECT_EQ(s.spurious, 0u);
  EXPECT_DOUBLE_EQ(s.tsa_binary, 1.);
  EXPECT_DOUBLE_EQ(s.mean_iou, 1.);
  EXPECT_DOUBLE_EQ(s.instance_f1, 1.);
  EXPECT_NEAR(s.boundary_error, 0., 1e-9);
  EXPECT_DOUBLE_EQ(s.exp_minus_tla, 1.);
}

TEST(Evaluation, AgainstAllGingiva)
{
  const std::vector<int> none(truth().size(), 0);
  const auto s = DS::evaluate_segmentation(jaw_soup(), truth(), none);
  EXPECT_DOUBLE_EQ(s.tsa_binary, 0.);
  EXPECT_EQ(s.found, 0u);
  EXPECT_EQ(s.missed, 14u);
  EXPECT_DOUBLE_EQ(s.mean_iou, 0.);
  EXPECT_TRUE(std::isnan(s.boundary_error));
  EXPECT_NEAR(s.exp_minus_tla, std::exp(-5.), 1e-12);
}

TEST(Evaluation, PermutedLabelsScoreAsItself)
{
  std::vector<int> perm(15);
  std::iota(perm.begin(), perm.end(), 0);
  std::reverse(perm.begin() + 1, perm.end()); // 1..14 -> 14..1, 0 stays
  std::vector<int> pred(truth().size());
  for(std::size_t f = 0; f < pred.size(); ++f)
    pred[f] = perm[truth()[f]] + (truth()[f] > 0 ? 100 : 0);
  const auto s = DS::evaluate_segmentation(jaw_soup(), truth(), pred);
  EXPECT_EQ(s.found, 14u);
  EXPECT_DOUBLE_EQ(s.tsa_binary, 1.);
  EXPECT_DOUBLE_EQ(s.mean_iou, 1.);
  EXPECT_NEAR(s.boundary_error, 0., 1e-9);
}

TEST(Evaluation, GrownByOneRingOfFaces)
{
  const auto& soup = jaw_soup();
  const auto& gt = truth();
  // faces touching a tooth at a vertex join that tooth
  std::vector<int> vertex_tooth(soup.points.size(), 0);
  for(std::size_t f = 0; f < gt.size(); ++f)
    if(gt[f] > 0)
      for(std::size_t v : soup.triangles[f])
        vertex_tooth[v] = vertex_tooth[v] == 0 ? gt[f] : std::min(vertex_tooth[v], gt[f]);
  std::vector<int> grown = gt;
  for(std::size_t f = 0; f < gt.size(); ++f)
    if(gt[f] == 0)
      for(std::size_t v : soup.triangles[f])
        if(vertex_tooth[v] > 0)
          grown[f] = vertex_tooth[v];
  const auto s = DS::evaluate_segmentation(soup, gt, grown);
  const double edge = test_helpers::small_jaw().target_edge_length;
  EXPECT_EQ(s.found, 14u);
  EXPECT_LT(s.mean_iou, 0.99);
  EXPECT_GT(s.mean_iou, 0.7);
  EXPECT_LT(s.tsa_binary, 1.);
  EXPECT_GT(s.boundary_error, 0.3 * edge) << "edge " << edge;
  EXPECT_LT(s.boundary_error, 1.5 * edge) << "edge " << edge;
}

TEST(Evaluation, MergedTeethCountOneFoundAndOneMissed)
{
  std::vector<int> pred = truth();
  for(int& l : pred)
    if(l == 2)
      l = 1; // teeth 1 and 2 predicted as one
  const auto s = DS::evaluate_segmentation(jaw_soup(), truth(), pred);
  EXPECT_EQ(s.predicted_teeth, 13u);
  EXPECT_GE(s.found, 12u);
  EXPECT_LE(s.found, 13u);
  EXPECT_GE(s.missed, 1u);
  EXPECT_DOUBLE_EQ(s.tsa_binary, 1.); // the binary score does not see merges
}

TEST(Evaluation, RejectsWrongSizes)
{
  EXPECT_THROW(DS::evaluate_segmentation(jaw_soup(), truth(), {0, 1}), DS::Parameter_error);
}

// the boundary error's curve distance: through the AABB tree (used on long curves), the same number
// as with every segment searched, bit for bit
TEST(Evaluation, CurveDistanceIsTheBruteForceOne)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  auto wavy_loop = [&](double radius, std::size_t n, double phase) {
    std::vector<DS::internal::Segment> c;
    std::vector<std::array<double, 3> > p;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double a = 2. * CGAL_PI * double(i) / double(n) + phase;
      p.push_back({{radius * std::cos(a) + jitter(random), radius * std::sin(a) + jitter(random), jitter(random)}});
    }
    for(std::size_t i = 0; i < n; ++i)
      c.push_back({{p[i], p[(i + 1) % n]}});
    return c;
  };
  for(std::size_t n : {std::size_t(10), std::size_t(40), std::size_t(400), std::size_t(3000)})
  {
    const auto A = wavy_loop(5., n, 0.), B = wavy_loop(5.2, n + 7, 0.01);
    const std::size_t whole = std::numeric_limits<std::size_t>::max(); // every segment searched
    EXPECT_EQ(DS::internal::mean_curve_distance(A, B, 0), DS::internal::mean_curve_distance(A, B, whole)) << n;
    EXPECT_EQ(DS::internal::mean_curve_distance(B, A, 0), DS::internal::mean_curve_distance(B, A, whole)) << n;
    EXPECT_GT(DS::internal::mean_curve_distance(A, B), 0.01) << n; // two loops 0.2 apart, jittered by 0.3
    EXPECT_LT(DS::internal::mean_curve_distance(A, B), 0.6) << n;
  }
}
