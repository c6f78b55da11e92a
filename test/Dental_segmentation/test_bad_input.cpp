// segment_teeth on bad or unusual input: each case gets a clear error (a DS::Error naming the
// problem) or a documented repair and then a correct result, never a crash or silently wrong
// labels. The table of outcomes is in the user manual (section "Bad input").
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "test_helpers.h"

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef CGAL::Epick::Point_3 Point;
typedef CGAL::Epick::Vector_3 Vector;

namespace {

const DS::Synthetic_jaw& jaw()
{
  static const DS::Synthetic_jaw g =
      test_helpers::posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 430, {}, 0., 20000);
  return g;
}

DS::Segmentation_scores scores(const Mesh& mesh, const std::vector<int>& truth, const std::vector<int>& labels)
{
  return DS::evaluate_segmentation(DS::IO::triangle_soup_of_mesh(mesh), truth, labels);
}

// the message of the DS::Error that segment_teeth throws on `mesh`, or "" when it does not throw
std::string error_of(const Mesh& mesh)
{
  try
  {
    std::vector<int> l(mesh.number_of_faces());
    DS::segment_teeth(mesh, CGAL::make_property_map(l));
  }
  catch(const DS::Error& e)
  {
    return e.what();
  }
  return "";
}

// `mesh` with all points scaled by `s` about the origin
Mesh scaled(const Mesh& mesh, double s)
{
  Mesh m = mesh;
  for(auto v : m.vertices())
    m.point(v) = CGAL::ORIGIN + s * (m.point(v) - CGAL::ORIGIN);
  return m;
}

} // namespace

// debris: small closed pieces beside the arch are left out of steps 1-2 and labelled gingiva, and
// the teeth are unchanged
TEST(BadInput, DebrisComponentsAreGingiva)
{
  Mesh m = jaw().mesh;
  CGAL::Bbox_3 box;
  for(auto v : m.vertices())
    box += m.point(v).bbox();
  for(int k = 0; k < 3; ++k)
  {
    const Vector at(box.xmax() + 5. + 6. * k, box.ymin(), box.zmin());
    CGAL::make_tetrahedron(Point(0, 0, 0) + at, Point(2, 0, 0) + at, Point(0, 2, 0) + at, Point(0, 0, 2) + at, m);
  }
  std::vector<int> truth = jaw().face_labels;
  truth.resize(m.number_of_faces(), 0);
  std::vector<int> labels(m.number_of_faces(), -1);
  const auto s = DS::segment_teeth(m, CGAL::make_property_map(labels));
  for(std::size_t f = jaw().face_labels.size(); f < labels.size(); ++f)
    EXPECT_EQ(labels[f], 0) << "debris face " << f;
  const DS::Segmentation_scores sc = scores(m, truth, labels);
  std::cout << "with debris: " << sc.found << " teeth found, TSA_binary " << sc.tsa_binary << "\n";
  EXPECT_EQ(sc.found, jaw().teeth.size());
  EXPECT_GE(sc.tsa_binary, 0.98);
}

// a scan in metres or in micrometres: a clear error that names the size and the likely unit
TEST(BadInput, WrongUnitsAreRejected)
{
  const std::string metres = error_of(scaled(jaw().mesh, 0.001));
  const std::string micrometres = error_of(scaled(jaw().mesh, 1000.));
  std::cout << "metres: " << metres << "\nmicrometres: " << micrometres << "\n";
  EXPECT_NE(metres.find("if it is in metres, scale it by 1000"), std::string::npos) << metres;
  EXPECT_NE(micrometres.find("if it is in micrometres, scale it by 0.001"), std::string::npos) << micrometres;
}

// non-finite coordinates, an empty mesh, a tiny mesh, a mesh with no teeth: clear errors
TEST(BadInput, ClearErrors)
{
  Mesh nan = jaw().mesh;
  nan.point(*nan.vertices().begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const std::string e_nan = error_of(nan);
  EXPECT_NE(e_nan.find("non-finite"), std::string::npos) << e_nan;
  EXPECT_NE(error_of(Mesh()).find("no faces"), std::string::npos);
  Mesh tiny;
  CGAL::make_grid(5, 5, tiny, true); // 50 faces, 50 mm
  const std::string e_tiny = error_of(scaled(tiny, 10.));
  std::cout << "tiny: " << e_tiny << "\n";
  EXPECT_NE(e_tiny.find("does not look like a dental arch"), std::string::npos) << e_tiny;
  Mesh plate;
  CGAL::make_grid(60, 40, plate, true);
  const std::string e_plate = error_of(plate);
  std::cout << "flat plate: " << e_plate << "\n";
  EXPECT_NE(e_plate.find("does not look like a dental arch"), std::string::npos) << e_plate;
}

// zero-area and needle triangles inside the arch: no crash, the same teeth
TEST(BadInput, DegenerateTrianglesInside)
{
  Mesh m = jaw().mesh;
  // collapse every 97th face onto the midpoint of one of its edges (zero area), and stretch every
  // 89th into a needle
  std::size_t k = 0;
  for(auto f : m.faces())
  {
    ++k;
    const auto h = m.halfedge(f);
    const auto a = m.source(h), b = m.target(h), c = m.target(m.next(h));
    if(k % 97 == 0)
      m.point(c) = CGAL::midpoint(m.point(a), m.point(b));
    else if(k % 89 == 0)
      m.point(c) = m.point(a) + 1e-7 * (m.point(c) - m.point(a));
  }
  std::vector<int> labels(m.number_of_faces(), -1);
  const auto s = DS::segment_teeth(m, CGAL::make_property_map(labels));
  const DS::Segmentation_scores sc = scores(m, jaw().face_labels, labels);
  std::cout << "degenerate triangles: " << sc.found << " teeth found, TSA_binary " << sc.tsa_binary << "\n";
  EXPECT_EQ(sc.found, jaw().teeth.size());
  EXPECT_GE(sc.tsa_binary, 0.97);
}

namespace {

DS::Synthetic_jaw plain_jaw(DS::Jaw j, std::vector<int> missing = {})
{
  DS::Synthetic_jaw_options o;
  o.jaw = j;
  o.number_of_faces = 20000;
  o.missing_teeth = missing;
  return DS::make_synthetic_jaw(o);
}

std::vector<std::string> warnings_of(const Mesh& mesh)
{
  std::vector<int> labels(mesh.number_of_faces());
  return DS::segment_teeth(mesh, CGAL::make_property_map(labels)).warnings();
}

} // namespace

// both jaws in one file, facing each other as in occlusion: a clear error that says so
TEST(BadInput, BothJawsInOneFileAreRejected)
{
  Mesh both = plain_jaw(DS::Jaw::LOWER).mesh;
  Mesh upper = plain_jaw(DS::Jaw::UPPER).mesh;
  for(auto v : upper.vertices()) // turned over (180 degrees about x) and lifted to face the lower jaw
  {
    const Point& p = upper.point(v);
    upper.point(v) = Point(p.x(), -p.y(), 25. - p.z());
  }
  CGAL::copy_face_graph(upper, both);
  const std::string e = error_of(both);
  std::cout << "both jaws: " << e << "\n";
  EXPECT_NE(e.find("both jaws in one file"), std::string::npos) << e;
}

// a single tooth, and an arch of front teeth only with long toothless ridges: the segmentation
// runs but warns that it is unreliable; a full arch gets no warning
TEST(BadInput, FewTeethAreFlaggedAsUnreliable)
{
  const std::vector<std::string> full = warnings_of(plain_jaw(DS::Jaw::UPPER).mesh);
  EXPECT_TRUE(full.empty()) << full.front();
  const std::vector<std::string> single =
      warnings_of(plain_jaw(DS::Jaw::UPPER, {11, 12, 13, 14, 15, 16, 17, 22, 23, 24, 25, 26, 27}).mesh);
  ASSERT_FALSE(single.empty());
  std::cout << "single tooth: " << single.front() << "\n";
  EXPECT_NE(single.back().find("unreliable"), std::string::npos);
  const std::vector<std::string> front = warnings_of(plain_jaw(DS::Jaw::LOWER, {34, 35, 36, 37, 44, 45, 46, 47}).mesh);
  ASSERT_FALSE(front.empty());
  std::cout << "front teeth only: " << front.front() << "\n";
}
