// The procedural jaw's surfaces are free of self-intersections; the plaster one is closed and
// bounds a volume with outward normals; an upper one covers its palate.
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include "test_helpers.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

namespace DS = CGAL::Dental_segmentation;
namespace PMP = CGAL::Polygon_mesh_processing;

TEST(SyntheticJawGeometry, IntraoralHasNoSelfIntersection)
{
  EXPECT_FALSE(PMP::does_self_intersect(test_helpers::small_jaw().mesh));
}

TEST(SyntheticJawGeometry, CrowdedNoisyJawHasNoSelfIntersection)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 15000;
  o.crowding = 1.0;
  o.noise_amplitude = 0.03;
  o.seed = 5;
  const auto jaw = DS::make_synthetic_jaw(o);
  EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
}

namespace {

// the faces whose centroid is within 6 mm (in plan view) of the arch's inner middle: the point
// halfway between the centroid of the two last molars' crown tips and that of the incisors'
std::vector<DS::Synthetic_jaw::Mesh::Face_index> faces_in_the_middle(const DS::Synthetic_jaw& jaw)
{
  std::vector<DS::Synthetic_jaw::Mesh::Face_index> result;
  const auto& t = jaw.teeth;
  if(t.size() != 14u)
    return result;
  const auto back = CGAL::midpoint(t.front().crown_tip, t.back().crown_tip);
  const auto front = CGAL::midpoint(t[6].crown_tip, t[7].crown_tip);
  const auto middle = CGAL::midpoint(back, front);
  for(auto f : faces(jaw.mesh))
  {
    CGAL::Epick::Vector_3 c(0, 0, 0);
    for(auto v : vertices_around_face(halfedge(f, jaw.mesh), jaw.mesh))
      c = c + (jaw.mesh.point(v) - CGAL::ORIGIN) / 3.;
    const double dx = c.x() - middle.x(), dy = c.y() - middle.y();
    if(dx * dx + dy * dy < 36.)
      result.push_back(f);
  }
  return result;
}

} // namespace

// a plaster model is one closed solid; an upper one has a palate over the inside of its arch,
// facing the teeth, with the flat base plate under it, both gingiva; a lower one is a horseshoe
TEST(SyntheticJawGeometry, PlasterIsClosedOutwardAndSelfIntersectionFree)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 15000;
  o.style = DS::Scan_style::PLASTER;
  for(DS::Jaw j : {DS::Jaw::LOWER, DS::Jaw::UPPER})
  {
    o.jaw = j;
    const auto jaw = DS::make_synthetic_jaw(o);
    EXPECT_TRUE(CGAL::is_closed(jaw.mesh));
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
    EXPECT_TRUE(PMP::is_outward_oriented(jaw.mesh));
    EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
    ASSERT_EQ(jaw.teeth.size(), 14u);
    std::size_t facing_teeth = 0, facing_away = 0, teeth = 0;
    const auto middle = faces_in_the_middle(jaw);
    for(auto f : middle)
    {
      const double n = PMP::compute_face_normal(f, jaw.mesh) * jaw.occlusal_up;
      facing_teeth += n > 0.5 ? 1 : 0;
      facing_away += n < -0.9 ? 1 : 0;
      teeth += jaw.face_labels[static_cast<std::size_t>(f)] != 0 ? 1 : 0;
    }
    if(j == DS::Jaw::UPPER)
    {
      EXPECT_GT(facing_teeth, 15u);
      EXPECT_GT(facing_away, 15u);
    }
    else
      EXPECT_EQ(middle.size(), 0u);
    EXPECT_EQ(teeth, 0u);
  }
}

// the palate: an upper intraoral jaw is one surface with one rim, whose plan view covers the
// inside of the arch (between the lingual gums) with gingiva; without the palate the middle is
// empty, as on a lower jaw
TEST(SyntheticJawGeometry, UpperIntraoralCoversItsPalate)
{
  namespace P = DS::parameters;
  for(bool palate : {true, false})
  {
    SCOPED_TRACE(palate ? "with palate" : "without palate");
    // the default (options), and the named parameter that turns it off
    DS::Synthetic_jaw_options o;
    o.number_of_faces = 12000;
    o.jaw = DS::Jaw::UPPER;
    o.seed = 3;
    const auto jaw = palate ? DS::make_synthetic_jaw(o)
                            : DS::make_synthetic_jaw(P::jaw(DS::Jaw::UPPER, P::palate(false, P::number_of_faces(12000, P::random_seed(3)))));
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
    EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
    std::vector<DS::Synthetic_jaw::Mesh::Halfedge_index> rims;
    PMP::extract_boundary_cycles(jaw.mesh, std::back_inserter(rims));
    EXPECT_EQ(rims.size(), 1u);
    ASSERT_EQ(jaw.teeth.size(), 14u);
    const auto middle = faces_in_the_middle(jaw);
    const std::size_t inside = middle.size();
    std::size_t inside_teeth = 0;
    for(auto f : middle)
      inside_teeth += jaw.face_labels[static_cast<std::size_t>(f)] != 0 ? 1 : 0;
    if(palate)
      EXPECT_GT(inside, 30u);
    else
      EXPECT_EQ(inside, 0u);
    EXPECT_EQ(inside_teeth, 0u);
  }
}

// brackets stand out of the buccal faces of their crowns and are labelled as their teeth: the
// same jaw with them has more tooth area (157 mm2 more, the brackets' sides, measured), the same
// gum area, and is still free of self-intersections
TEST(SyntheticJawGeometry, BracketsAreBondedToTheirTeeth)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 12000;
  o.seed = 7;
  o.crowding = 0.5;
  auto areas = [](const DS::Synthetic_jaw& jaw) {
    std::pair<double, double> a(0., 0.); // teeth, gingiva
    for(auto f : faces(jaw.mesh))
      (jaw.face_labels[std::size_t(f)] > 0 ? a.first : a.second) += PMP::face_area(f, jaw.mesh);
    return a;
  };
  const auto plain = areas(DS::make_synthetic_jaw(o));
  o.brackets = true;
  const auto jaw = DS::make_synthetic_jaw(o);
  const auto with = areas(jaw);
  std::cout << "tooth area " << plain.first << " -> " << with.first << " mm2, gingiva " << plain.second << " -> "
            << with.second << " mm2\n";
  EXPECT_GT(with.first, plain.first + 100.);
  EXPECT_NEAR(with.second, plain.second, 0.03 * plain.second);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
  EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
}
