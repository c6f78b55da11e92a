// The procedural jaw: topology, labels, ground truth, options, determinism.
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include "test_helpers.h"

#include <CGAL/boost/graph/helpers.h>

#include <map>
#include <set>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;

namespace {
std::size_t border_cycles(const Mesh& m)
{
  std::set<Mesh::Halfedge_index> seen;
  std::size_t n = 0;
  for(auto h : halfedges(m))
    if(is_border(h, m) && !seen.count(h))
    {
      ++n;
      for(auto g : CGAL::halfedges_around_face(h, m))
        seen.insert(g);
    }
  return n;
}
bool has_non_manifold_vertex(const Mesh& m)
{
  for(auto v : vertices(m))
  {
    std::size_t border = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, m), m))
      border += is_border(h, m) ? 1 : 0;
    if(border > 1)
      return true;
  }
  return false;
}
} // namespace

TEST(SyntheticJaw, IntraoralLowerIsAValidOpenArchWithFourteenTeeth)
{
  const auto& jaw = test_helpers::small_jaw();
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
  EXPECT_TRUE(CGAL::is_triangle_mesh(jaw.mesh));
  EXPECT_EQ(border_cycles(jaw.mesh), 1u);
  EXPECT_FALSE(has_non_manifold_vertex(jaw.mesh));
  EXPECT_NEAR(double(jaw.mesh.number_of_faces()), 12000., 0.15 * 12000.);
  ASSERT_EQ(jaw.face_labels.size(), jaw.mesh.number_of_faces());
  ASSERT_EQ(jaw.teeth.size(), 14u);
  std::map<int, std::size_t> count;
  for(int l : jaw.face_labels)
    ++count[l];
  EXPECT_EQ(count.size(), 15u);
  EXPECT_GT(count[0], jaw.face_labels.size() / 3); // the gingiva is the largest class
  for(const auto& t : jaw.teeth)
    EXPECT_GT(count[t.label], 100u) << "tooth " << t.fdi;
  EXPECT_EQ(jaw.occlusal_up, CGAL::Epick::Vector_3(0, 0, 1));
}

TEST(SyntheticJaw, FDINumbersAndClassesAlongTheArch)
{
  const auto& jaw = test_helpers::small_jaw();
  const std::vector<int> fdi = {47, 46, 45, 44, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37};
  for(std::size_t k = 0; k < jaw.teeth.size(); ++k)
  {
    const auto& t = jaw.teeth[k];
    EXPECT_EQ(t.label, int(k) + 1);
    EXPECT_EQ(t.fdi, fdi[k]);
    EXPECT_EQ(t.tooth_class, DS::tooth_class_of_fdi(t.fdi));
    const std::size_t expected = t.tooth_class == DS::Tooth_class::INCISOR ? 2 :
                                 t.tooth_class == DS::Tooth_class::CANINE ? 1 :
                                 t.tooth_class == DS::Tooth_class::PREMOLAR ? 2 : (t.fdi == 36 || t.fdi == 46 ? 5 : 4);
    EXPECT_EQ(t.feature_points.size(), expected) << t.fdi;
  }
  // right side at negative x, left at positive x (patient's frame)
  EXPECT_LT(jaw.teeth.front().crown_tip.x(), 0.);
  EXPECT_GT(jaw.teeth.back().crown_tip.x(), 0.);
}

TEST(SyntheticJaw, RealisticSizesAndFeaturePointsOnTheirTooth)
{
  const auto& jaw = test_helpers::small_jaw();
  // arch: about 50 mm wide and 45 mm deep
  CGAL::Bbox_3 box;
  for(auto v : vertices(jaw.mesh))
    box += jaw.mesh.point(v).bbox();
  EXPECT_GT(box.xmax() - box.xmin(), 45.);
  EXPECT_LT(box.xmax() - box.xmin(), 65.);
  EXPECT_GT(box.ymax() - box.ymin(), 38.);
  EXPECT_LT(box.ymax() - box.ymin(), 60.);
  // every feature point is on a face of its own tooth (or next to it), and above the gum line
  for(const auto& t : jaw.teeth)
    for(const auto& p : t.feature_points)
    {
      double best = 1e9;
      int label = -1;
      for(auto f : faces(jaw.mesh))
      {
        const auto q = jaw.mesh.point(target(halfedge(f, jaw.mesh), jaw.mesh));
        const double d = CGAL::squared_distance(p, q);
        if(d < best)
        {
          best = d;
          label = jaw.face_labels[f];
        }
      }
      EXPECT_EQ(label, t.label) << "feature point of " << t.fdi;
      EXPECT_GT(p.z(), 12.) << t.fdi;
    }
}

TEST(SyntheticJaw, Deterministic)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 6000;
  o.crowding = 0.5;
  o.noise_amplitude = 0.02;
  o.seed = 11;
  const auto a = DS::make_synthetic_jaw(o);
  const auto b = DS::make_synthetic_jaw(o);
  ASSERT_EQ(a.mesh.number_of_vertices(), b.mesh.number_of_vertices());
  for(auto v : vertices(a.mesh))
    ASSERT_EQ(a.mesh.point(v), b.mesh.point(v));
  EXPECT_EQ(a.face_labels, b.face_labels);
  o.seed = 12;
  const auto c = DS::make_synthetic_jaw(o);
  EXPECT_FALSE(c.mesh.number_of_vertices() == a.mesh.number_of_vertices() &&
               c.mesh.point(*vertices(c.mesh).begin()) == a.mesh.point(*vertices(a.mesh).begin()));
}

TEST(SyntheticJaw, MissingTeethSkipTheirFDINumbers)
{
  const auto jaw = DS::make_synthetic_jaw(DS::parameters::missing_teeth(std::vector<int>{36, 42},
                                          DS::parameters::number_of_faces(6000)));
  ASSERT_EQ(jaw.teeth.size(), 12u);
  std::set<int> fdis;
  for(const auto& t : jaw.teeth)
    fdis.insert(t.fdi);
  EXPECT_FALSE(fdis.count(36));
  EXPECT_FALSE(fdis.count(42));
  EXPECT_TRUE(fdis.count(35) && fdis.count(37) && fdis.count(41) && fdis.count(43));
  std::set<int> labels(jaw.face_labels.begin(), jaw.face_labels.end());
  EXPECT_EQ(labels.size(), 13u);
}

TEST(SyntheticJaw, UpperJawWithThirdMolarsPointsDown)
{
  const auto jaw = DS::make_synthetic_jaw(DS::parameters::jaw(DS::Jaw::UPPER,
                                          DS::parameters::third_molars(true, DS::parameters::number_of_faces(8000))));
  ASSERT_EQ(jaw.teeth.size(), 16u);
  EXPECT_EQ(jaw.teeth.front().fdi, 18);
  EXPECT_EQ(jaw.teeth.back().fdi, 28);
  EXPECT_EQ(jaw.occlusal_up, CGAL::Epick::Vector_3(0, 0, -1));
  for(const auto& t : jaw.teeth)
    EXPECT_LT(t.crown_tip.z(), -12.);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
}

TEST(SyntheticJaw, RigidPoseMovesMeshAndGroundTruthTogether)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 6000;
  const auto plain = DS::make_synthetic_jaw(o);
  o.has_pose = true;
  o.pose = DS::random_rigid_transformation(3);
  const auto moved = DS::make_synthetic_jaw(o);
  ASSERT_EQ(plain.mesh.number_of_vertices(), moved.mesh.number_of_vertices());
  auto vp = vertices(plain.mesh).begin();
  for(auto v : vertices(moved.mesh))
    ASSERT_LT(CGAL::squared_distance(o.pose(plain.mesh.point(*vp++)), moved.mesh.point(v)), 1e-16);
  EXPECT_EQ(plain.face_labels, moved.face_labels);
  const auto up = o.pose(plain.occlusal_up);
  EXPECT_LT((up - moved.occlusal_up).squared_length(), 1e-20);
  EXPECT_LT(CGAL::squared_distance(o.pose(plain.teeth[3].feature_points[0]), moved.teeth[3].feature_points[0]), 1e-16);
}

TEST(SyntheticJaw, RejectsBadOptions)
{
  EXPECT_THROW(DS::make_synthetic_jaw(DS::parameters::number_of_faces(10)), DS::Parameter_error);
  EXPECT_THROW(DS::make_synthetic_jaw(DS::parameters::missing_teeth(std::vector<int>{11})), DS::Parameter_error);
  EXPECT_THROW(DS::make_synthetic_jaw(DS::parameters::crowding(-1.)), DS::Parameter_error);
  EXPECT_THROW(DS::make_synthetic_jaw(DS::parameters::noise_amplitude(3.)), DS::Parameter_error);
}
