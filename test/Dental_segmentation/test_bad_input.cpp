// segment_teeth on bad or unusual input: each case gets a clear error (a DS::Error naming the
// problem) or a documented repair and then a correct result, never a crash or silently wrong
// labels. The table of outcomes is in the user manual (section "Bad input").
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "test_helpers.h"

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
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
  // centimetres (the arch 6-9 units across) and inches
  const std::string centimetres = error_of(scaled(jaw().mesh, 0.1));
  const std::string inches = error_of(scaled(jaw().mesh, 1. / 25.4));
  std::cout << "centimetres: " << centimetres << "\ninches: " << inches << "\n";
  EXPECT_NE(centimetres.find("if it is in centimetres, scale it by 10"), std::string::npos) << centimetres;
  EXPECT_NE(inches.find("if it is in inches, scale it by 25.4"), std::string::npos) << inches;
}

// an OBJ with a quad face: the quad is split into triangles (CGAL's triangulate_faces), the scan
// segments like its triangulated copy, the repair report says so, and the labelled PLY has the
// file's own faces, the quad with one label
TEST(BadInput, QuadFacesAreTriangulated)
{
  const DS::IO::Triangle_soup soup = DS::IO::triangle_soup_of_mesh(jaw().mesh);
  // two triangles of a crown that share an edge: (a, b, c) and (b, a, d) make the quad (a, d, b, c)
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> directed;
  for(std::size_t t = 0; t < soup.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
      directed[{soup.triangles[t][k], soup.triangles[t][(k + 1) % 3]}] = t;
  std::size_t t0 = 0, t1 = 0, a = 0, b = 0, c = 0, d = 0;
  for(t0 = 0; t0 < soup.triangles.size(); ++t0)
  {
    if(jaw().face_labels[t0] == 0)
      continue;
    a = soup.triangles[t0][0], b = soup.triangles[t0][1], c = soup.triangles[t0][2];
    auto it = directed.find({b, a});
    if(it == directed.end() || jaw().face_labels[it->second] != jaw().face_labels[t0])
      continue;
    t1 = it->second;
    for(std::size_t v : soup.triangles[t1])
      if(v != a && v != b)
        d = v;
    break;
  }
  ASSERT_LT(t0, soup.triangles.size());
  auto write_obj = [&](const std::string& file, const std::vector<std::vector<std::size_t> >& faces) {
    std::ofstream out(file);
    out.precision(17);
    for(const auto& p : soup.points)
      out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& f : faces)
    {
      out << "f";
      for(std::size_t v : f)
        out << " " << v + 1;
      out << "\n";
    }
  };
  std::vector<std::vector<std::size_t> > faces;
  for(std::size_t t = 0; t < soup.triangles.size(); ++t)
    if(t == t0)
      faces.push_back({a, d, b, c});
    else if(t != t1)
      faces.push_back({soup.triangles[t][0], soup.triangles[t][1], soup.triangles[t][2]});
  const std::string quad_file = test_helpers::temp_path("quad.obj");
  write_obj(quad_file, faces);

  DS::IO::Scan<Mesh> quad;
  DS::IO::read_scan(quad_file, quad);
  EXPECT_EQ(quad.report.triangulated_faces, 1u);
  EXPECT_EQ(quad.input.polygons.size(), faces.size());
  EXPECT_EQ(quad.input.triangles.size(), soup.triangles.size());
  EXPECT_NE(quad.report.summary().find("1 face that is not a triangle split into triangles"), std::string::npos)
      << quad.report.summary();
  // its triangulated copy: the same triangles, each a face of the file
  std::vector<std::vector<std::size_t> > triangles;
  for(const auto& t : quad.input.triangles)
    triangles.push_back({t[0], t[1], t[2]});
  const std::string copy_file = test_helpers::temp_path("quad_triangulated.obj");
  write_obj(copy_file, triangles);
  DS::IO::Scan<Mesh> copy;
  DS::IO::read_scan(copy_file, copy);
  EXPECT_TRUE(copy.report.unchanged()) << copy.report.summary();

  std::vector<int> quad_mesh_labels(quad.mesh.number_of_faces()), copy_mesh_labels(copy.mesh.number_of_faces());
  DS::segment_teeth(quad.mesh, CGAL::make_property_map(quad_mesh_labels));
  DS::segment_teeth(copy.mesh, CGAL::make_property_map(copy_mesh_labels));
  const std::vector<int> quad_labels = quad.labels_on_input_faces(CGAL::make_property_map(quad_mesh_labels));
  const std::vector<int> copy_labels = copy.labels_on_input_faces(CGAL::make_property_map(copy_mesh_labels));
  EXPECT_EQ(quad_labels, copy_labels);

  // the labelled PLY: the file's own faces (the quad is one), each with a label
  const std::string ply = test_helpers::temp_path("quad_labels.ply");
  DS::IO::write_labeled_PLY(ply, quad.input, quad_labels);
  const DS::IO::Triangle_soup back = DS::IO::read_triangle_soup(ply);
  ASSERT_EQ(back.polygons.size(), faces.size());
  EXPECT_EQ(back.polygons[t0 < t1 ? t0 : t0 - 1].size(), 4u);
  const std::vector<int> file_labels = quad.input.labels_on_file_faces(quad_labels);
  ASSERT_EQ(back.face_labels.size(), quad_labels.size());
  for(std::size_t t = 0; t < back.face_labels.size(); ++t)
    EXPECT_EQ(back.face_labels[t], file_labels[back.triangle_polygon[t]]) << "triangle " << t;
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
// runs but warns that it is unreliable (a low median confidence, an arch longer than any); a full
// arch gets no warning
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
  bool too_long = false; // the arch along the toothless ridges is longer than any dental arch
  for(const std::string& w : front)
    too_long = too_long || w.find("longer than any arch") != std::string::npos;
  EXPECT_TRUE(too_long) << front.front();
}
